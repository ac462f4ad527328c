// The stand-in's ANT network stack: TCP endpoints on real (loopback) sockets.
// Send queues an operation (a send's bytes go out at once, as far as the socket takes
// them); poll_network completes what the sockets allow and
// replies to the object's Extra entry with the completed message, as the stack's
// asynchronous replies do on the robot. Nothing blocks; nothing allocates after the
// endpoints exist. UDP endpoints are declared (UDPEndpointMsg.h) but not made.
//
// The SDK's handles keep their own fields, which belong to the stack: an endpoint's
// antModuleRef is (its Endpoint, its index), an antSharedBuffer's cookie the host
// address of its memory, the IP stack's antStackRef the OID of kIpStack below.
#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include <ant.h>
#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "ant_socket.hpp"
#include "internal.hpp"

// The stack's side of antSharedBuffer (a friend of it, by the SDK's name).
class antSharedBufferManager {
 public:
  static void assign(antSharedBuffer& buffer, MemoryRegionID region, void* address, uint32 size) {
    buffer.region = region;
    buffer.base = nullptr;
    buffer.size = size;
    buffer.cookie = address;
  }
  static void* address(const antSharedBuffer& buffer) { return buffer.cookie; }
  static void set_base(antSharedBuffer& buffer, void* base) { buffer.base = base; }
};

namespace openr_host {

namespace {

Impl& impl() { return Runtime::current()->impl(); }

antModuleRef module_ref(Impl& i, int index) {
  return antModuleRef(&i.endpoints[static_cast<std::size_t>(index)], static_cast<uint32>(index));
}

Endpoint* endpoint_of(const antModuleRef& ref) {
  Impl& i = impl();
  for (int k = 0; k < i.endpoint_count; ++k) {
    if (module_ref(i, k) == ref) return &i.endpoints[static_cast<std::size_t>(k)];
  }
  return nullptr;
}

void make_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

// Binds the endpoint's listening socket to loopback: the port the object asked for,
// unless the runtime's configuration says otherwise.
bool open_listener(Endpoint& e, int robot_port, int override_port) {
  if (e.listen_fd >= 0) return true;
  int bound_port = -1;
  const int fd = open_loopback_listener(override_port >= 0 ? override_port : robot_port, &bound_port);
  if (fd < 0) return false;
  e.listen_fd = fd;
  e.robot_port = robot_port;
  e.bound_port = bound_port;
  return true;
}

enum class Progress { kWaiting, kDone };

// Writes what the socket takes of a send now: done when all of it is written, or when
// the connection failed (op.sent then stays short of the message's size).
Progress write_some(PendingOp& op, const Endpoint& e) {
  auto* msg = reinterpret_cast<TCPEndpointSendMsg*>(op.message);
  while (op.sent < msg->size) {
    const ssize_t n = send(e.connection_fd, msg->buffer + op.sent,
                           static_cast<std::size_t>(msg->size - op.sent), MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return Progress::kWaiting;
    if (n <= 0) return Progress::kDone;
    op.sent += static_cast<int>(n);
  }
  return Progress::kDone;
}

// Tries to complete one operation; fills in the message's results when done.
Progress advance(PendingOp& op, int override_port) {
  auto* base = reinterpret_cast<TCPEndpointBaseMsg*>(op.message);
  Endpoint* e = endpoint_of(base->dstModule);
  if (e == nullptr) {
    base->error = TCP_OPERATION_INVALID;
    return Progress::kDone;
  }
  switch (base->dstOperation) {
    case TCPEndpoint_Operation_Listen: {
      auto* msg = reinterpret_cast<TCPEndpointListenMsg*>(op.message);
      if (!open_listener(*e, msg->lPort, override_port)) {
        msg->error = TCP_ADDRESSINUSE;
        return Progress::kDone;
      }
      const int fd = accept(e->listen_fd, nullptr, nullptr);
      if (fd < 0) return Progress::kWaiting;
      make_nonblocking(fd);
      e->connection_fd = fd;
      msg->error = TCP_SUCCESS;
      return Progress::kDone;
    }
    case TCPEndpoint_Operation_Receive: {
      auto* msg = reinterpret_cast<TCPEndpointReceiveMsg*>(op.message);
      const ssize_t n =
          recv(e->connection_fd, msg->buffer, static_cast<std::size_t>(msg->sizeMax), MSG_DONTWAIT);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return Progress::kWaiting;
      msg->error = n > 0 ? TCP_SUCCESS : (n == 0 ? TCP_CONNECTION_CLOSED : TCP_CONNECTION_RESET);
      msg->sizeMin = n > 0 ? static_cast<int>(n) : 0;
      return Progress::kDone;
    }
    case TCPEndpoint_Operation_Send: {
      auto* msg = reinterpret_cast<TCPEndpointSendMsg*>(op.message);
      if (write_some(op, *e) == Progress::kWaiting) return Progress::kWaiting;
      msg->error = op.sent == msg->size ? TCP_SUCCESS : TCP_CONNECTION_RESET;
      return Progress::kDone;
    }
    case TCPEndpoint_Operation_Close: {
      if (e->connection_fd >= 0) close(e->connection_fd);
      e->connection_fd = -1;
      base->error = TCP_SUCCESS;
      return Progress::kDone;
    }
    default: base->error = TCP_OPERATION_UNKNOWN; return Progress::kDone;
  }
}

void reply(Impl& i, PendingOp& op) {
  // The slot is freed before the handler runs, so that it can send the next operation.
  alignas(16) unsigned char message[sizeof op.message];
  std::memcpy(message, op.message, sizeof message);
  const int object = op.object;
  const Selector selector = op.selector;
  op.used = false;
  ObjectRecord& record = i.objects[static_cast<std::size_t>(object)];
  InObject in(i, object);  // the handler's log lines carry the object's name
  for (int x = 0; x < record.type->extras; ++x) {
    if (record.type->extra_selectors[x] == selector) record.type->extra[x](*record.object, message);
  }
}

}  // namespace

// The IP stack runs beside the objects, not after them: a send's bytes leave as soon as
// it is sent, not when the object's 32 ms cycle (and the simulator's work in it) is over.
// Its reply still comes from poll_network, as the stack's message would.
//
// The dog is a computer of its own; here it shares the PC's cores. The thread its bytes
// wake (the PC's reader) is queued on this core, behind the rest of the cycle (the
// camera's image, the objects' Ready): 0.5 ms on average and over 2 ms at times, unless
// an idle core's tick takes it first (docs/protocol.md, the round trip). So once bytes
// are out the emulator yields the core, as the dog's own CPU would never have held it.
void start_send(PendingOp& op) {
  auto* base = reinterpret_cast<TCPEndpointBaseMsg*>(op.message);
  if (base->dstOperation != TCPEndpoint_Operation_Send) return;
  const Endpoint* e = endpoint_of(base->dstModule);
  if (e == nullptr || e->connection_fd < 0) return;
  const int before = op.sent;
  write_some(op, *e);
  if (op.sent > before) sched_yield();
}

void close_endpoints(Impl& i) {
  for (int k = 0; k < i.endpoint_count; ++k) {
    Endpoint& e = i.endpoints[static_cast<std::size_t>(k)];
    if (e.connection_fd >= 0) close(e.connection_fd);
    if (e.listen_fd >= 0) close(e.listen_fd);
    e = Endpoint{};
  }
  i.endpoint_count = 0;
}

void Runtime::poll_network(int timeout_ms) {
  Impl& i = *impl_;
  std::array<pollfd, 16> fds{};
  std::size_t n = 0;
  for (PendingOp& op : i.ops) {
    if (!op.used || n == fds.size()) continue;
    auto* base = reinterpret_cast<antEnvMsg*>(op.message);
    Endpoint* e = endpoint_of(base->dstModule);
    if (e == nullptr) continue;
    const bool listening = base->dstOperation == TCPEndpoint_Operation_Listen;
    const int fd = listening ? e->listen_fd : e->connection_fd;
    if (fd < 0) continue;
    fds[n++] = {fd, static_cast<short>(base->dstOperation == TCPEndpoint_Operation_Send ? POLLOUT : POLLIN),
                0};
  }
  if (timeout_ms > 0) poll(fds.data(), n, timeout_ms);
  for (PendingOp& op : i.ops) {
    if (op.used && advance(op, config_.listen_port_override) == Progress::kDone) reply(i, op);
  }
}

}  // namespace openr_host

// ---- the ANT messages ----

namespace {
// The IP stack: its antStackRef holds the OID of this.
char kIpStack;
OID ip_stack() { return OID(&kIpStack); }
}  // namespace

antStackRef::antStackRef(char* name_) : disp(0) {
  if (std::strcmp(name_, "IPStack") == 0)
    oid = ip_stack();
  else
    oid.MakeInvalid();
}

antStackRef::~antStackRef() {}

boolean antEnvMsg::myOIDValid = 0;  // not FALSE: Types.h makes it NULL
OID antEnvMsg::myOID;

// The stack's modules answer themselves (poll_network); an object never needs to.
antError antEnvMsg::Reply() { return ANT_FAIL; }

int32 antEnvMsg::GetOperation() { return dstOperation; }
OID& antEnvMsg::GetSender() { return sender; }

antEnvMsg* antEnvMsg::Receive(ANTENVMSG msg) { return static_cast<antEnvMsg*>(msg); }

antError antEnvMsg::Send(antStackRef target, OID& sender_, int32 selector, int size) {
  openr_host::Impl& i = openr_host::impl();
  if (target.get_oid() != ip_stack() || size > static_cast<int>(sizeof(openr_host::PendingOp::message)))
    return ANT_FAIL;
  const int object = i.object_of(sender_);
  if (object < 0) return ANT_FAIL;
  for (openr_host::PendingOp& op : i.ops) {
    if (op.used) continue;
    sender = sender_;
    msgSize = size;
    invocationType = ANTENVMSG_SEND;
    contInfo = antEnvMsgContInfo(sender_, static_cast<uint32>(selector));
    op.used = true;
    op.object = object;
    op.selector = static_cast<Selector>(selector);
    op.size = size;
    op.sent = 0;
    std::memcpy(op.message, static_cast<const void*>(this), static_cast<std::size_t>(size));
    openr_host::start_send(op);
    return ANT_SUCCESS;
  }
  return ANT_NOMEMORY;
}

antError antEnvMsg::Call(antStackRef target, int size) {
  openr_host::Impl& i = openr_host::impl();
  if (target.get_oid() != ip_stack()) return ANT_FAIL;
  msgSize = size;
  invocationType = ANTENVMSG_CALL;
  if (dstOperation == antEnv_Operation_CreateSharedBuffer) {
    auto* msg = static_cast<antEnvCreateSharedBufferMsg*>(this);
    const MemoryRegionID id = i.allocate(msg->size);
    antSharedBufferManager::assign(msg->buffer, id, i.memory[id].get(), msg->size);
    msg->error = ANT_SUCCESS;
    return ANT_SUCCESS;
  }
  if (dstOperation == antEnv_Operation_CreateEndpoint) {
    auto* msg = static_cast<antEnvCreateEndpointMsg*>(this);
    if (msg->protocol != EndpointType_TCP || i.endpoint_count == static_cast<int>(i.endpoints.size())) {
      msg->error = ANT_FAIL;
      return ANT_FAIL;
    }
    msg->moduleRef = openr_host::module_ref(i, i.endpoint_count++);
    msg->error = ANT_SUCCESS;
    return ANT_SUCCESS;
  }
  return ANT_FAIL;
}

antError antSharedBuffer::Map() {
  void* address = antSharedBufferManager::address(*this);
  antSharedBufferManager::set_base(*this, address);
  return address != nullptr ? ANT_SUCCESS : ANT_FAIL;
}

antError antSharedBuffer::UnMap() {
  antSharedBufferManager::set_base(*this, nullptr);
  return ANT_SUCCESS;
}

// ---- addresses and printing ----

const IPAddress IP_ADDR_ANY(0);
const IPAddress IP_ADDR_BROADCAST(static_cast<uint32>(0xffffffffu));

IPAddress::IPAddress(byte _b1, byte _b2, byte _b3, byte _b4)
    : address((uint32(_b1) << 24) | (uint32(_b2) << 16) | (uint32(_b3) << 8) | uint32(_b4)) {}

// A dotted quad; 0 when str is not one.
IPAddress::IPAddress(const char* str) : address(0) {
  unsigned parts[4];
  char end = 0;
  if (std::sscanf(str, "%u.%u.%u.%u%c", &parts[0], &parts[1], &parts[2], &parts[3], &end) != 4) return;
  for (unsigned part : parts) {
    if (part > 255) return;
  }
  address = (parts[0] << 24) | (parts[1] << 16) | (parts[2] << 8) | parts[3];
}

// Writes number (0..255) in decimal, a dot before it unless first; returns the end.
char* IPAddress::intToAscii(char* buffer, int number, bool first) const {
  return buffer + std::sprintf(buffer, first ? "%d" : ".%d", number);
}

char* IPAddress::GetAsString(char* buffer) const {
  char* at = buffer;
  for (int shift = 24; shift >= 0; shift -= 8)
    at = intToAscii(at, static_cast<int>((address >> shift) & 0xff), shift == 24);
  return buffer;
}

OSTREAM& IPAddress::print(OSTREAM& os) const {
  char text[16];
  return os << GetAsString(text);
}

OSTREAM& antModuleRef::Print(OSTREAM& _os) const { return _os << "antModuleRef(" << index << ")"; }
OSTREAM& operator<<(OSTREAM& _os, const antModuleRef& _ref) { return _ref.Print(_os); }

const char* antErrorString(antError error) {
  switch (error) {
    case ANT_SUCCESS: return "ANT_SUCCESS";
    case ANT_FAIL: return "ANT_FAIL";
    case ANT_NOMEMORY: return "ANT_NOMEMORY";
    case ANT_INVALIDPTR: return "ANT_INVALIDPTR";
    case ANT_NO_STATE_TRANSITION: return "ANT_NO_STATE_TRANSITION";
    case ANT_SDU_BADRANGE: return "ANT_SDU_BADRANGE";
    case ANT_SDU_NOMORE_DATACELL: return "ANT_SDU_NOMORE_DATACELL";
    case ANT_SDU_NOOWNER: return "ANT_SDU_NOOWNER";
    case ANT_SDUPOOL_ALLOCATED: return "ANT_SDUPOOL_ALLOCATED";
    case ANT_SDUPOOL_NOTASSIGNED: return "ANT_SDUPOOL_NOTASSIGNED";
    case ANT_QUEUE_EMPTY: return "ANT_QUEUE_EMPTY";
    case ANT_QUEUE_STATE: return "ANT_QUEUE_STATE";
    case ANT_QUEUE_CLOSED: return "ANT_QUEUE_CLOSED";
    case ANT_QUEUE_REJECTED: return "ANT_QUEUE_REJECTED";
    case ANT_QUEUE_BLOCKED: return "ANT_QUEUE_BLOCKED";
    case ANT_INVALIDMODULEID: return "ANT_INVALIDMODULEID";
    case ANT_TMR_TYPE_INVALID: return "ANT_TMR_TYPE_INVALID";
    case ANT_TMR_MAXNMBR_REACHED: return "ANT_TMR_MAXNMBR_REACHED";
    case ANT_NOMESSAGES: return "ANT_NOMESSAGES";
    case ANT_NAMING_ENTRY_EXISTS: return "ANT_NAMING_ENTRY_EXISTS";
    case ANT_NAMING_NO_SUCH_NAME: return "ANT_NAMING_NO_SUCH_NAME";
    case ANT_NAMING_NAME_INVALID: return "ANT_NAMING_NAME_INVALID";
    case ANT_REGISTRY_DUPLICATE_KEY: return "ANT_REGISTRY_DUPLICATE_KEY";
    case ANT_REGISTRY_NO_KEY: return "ANT_REGISTRY_NO_KEY";
    case ANT_REGISTRY_WRONG_TYPE: return "ANT_REGISTRY_WRONG_TYPE";
    case ANT_REGISTRY_INVALID_KEY: return "ANT_REGISTRY_INVALID_KEY";
    case ANT_REGISTRY_INVALID_VALUE: return "ANT_REGISTRY_INVALID_VALUE";
    case ANT_ENDPOINT_NOFACTORY: return "ANT_ENDPOINT_NOFACTORY";
    case ANT_NOT_INITIALIZED: return "ANT_NOT_INITIALIZED";
    case ANT_INITIALIZING: return "ANT_INITIALIZING";
  }
  return "ANT_?";
}

OSTREAM& operator<<(OSTREAM& os, antError error) { return os << antErrorString(error); }
