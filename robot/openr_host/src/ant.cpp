// The stand-in's ANT network stack: TCP endpoints on real (loopback) sockets.
// Send queues an operation; poll_network completes what the sockets allow and
// replies to the object's Extra entry with the completed message, as the stack's
// asynchronous replies do on the robot. Nothing blocks; nothing allocates after the
// endpoints exist.
#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include <ant.h>
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "internal.hpp"

namespace openr_host {

namespace {

Impl& impl() { return Runtime::current()->impl(); }

Endpoint* endpoint_of(const antModuleRef& ref) {
  Impl& i = impl();
  return ref.index >= 0 && ref.index < i.endpoint_count ? &i.endpoints[static_cast<std::size_t>(ref.index)]
                                                        : nullptr;
}

void make_nonblocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

// Binds the endpoint's listening socket to loopback: the port the object asked for,
// unless the runtime's configuration says otherwise.
bool open_listener(Endpoint& e, int robot_port, int override_port) {
  if (e.listen_fd >= 0) return true;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  const int yes = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(override_port >= 0 ? override_port : robot_port));
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(fd, 1) != 0) {
    close(fd);
    return false;
  }
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  make_nonblocking(fd);
  e.listen_fd = fd;
  e.robot_port = robot_port;
  e.bound_port = ntohs(address.sin_port);
  return true;
}

enum class Progress { kWaiting, kDone };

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
      while (op.sent < msg->size) {
        const ssize_t n = send(e->connection_fd, msg->buffer + op.sent,
                               static_cast<std::size_t>(msg->size - op.sent), MSG_DONTWAIT | MSG_NOSIGNAL);
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return Progress::kWaiting;
        if (n <= 0) {
          msg->error = TCP_CONNECTION_RESET;
          return Progress::kDone;
        }
        op.sent += static_cast<int>(n);
      }
      msg->error = TCP_SUCCESS;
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
  for (int x = 0; x < record.type->extras; ++x) {
    if (record.type->extra_selectors[x] == selector) record.type->extra[x](*record.object, message);
  }
}

}  // namespace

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

antStackRef::antStackRef(const char* name) : valid_(std::strcmp(name, "IPStack") == 0) {}

antEnvMsg* antEnvMsg::Receive(ANTENVMSG msg) { return static_cast<antEnvMsg*>(msg); }

antError antEnvMsg::Send(antStackRef target, OID& sender, int32 selector, int size) {
  openr_host::Impl& i = openr_host::impl();
  if (!target.IsValid() || size > static_cast<int>(sizeof(openr_host::PendingOp::message))) return ANT_FAIL;
  const int object = i.object_of(sender);
  if (object < 0) return ANT_FAIL;
  for (openr_host::PendingOp& op : i.ops) {
    if (op.used) continue;
    op.used = true;
    op.object = object;
    op.selector = static_cast<Selector>(selector);
    op.size = size;
    op.sent = 0;
    std::memcpy(op.message, this, static_cast<std::size_t>(size));
    return ANT_SUCCESS;
  }
  return ANT_NOMEMORY;
}

antError antEnvMsg::Call(antStackRef target, int) {
  openr_host::Impl& i = openr_host::impl();
  if (!target.IsValid()) return ANT_FAIL;
  if (dstOperation == antEnv_Operation_CreateSharedBuffer) {
    auto* msg = static_cast<antEnvCreateSharedBufferMsg*>(this);
    const MemoryRegionID id = i.allocate(msg->size);
    msg->buffer.HostAssign(i.memory[id].get(), msg->size);
    msg->error = ANT_SUCCESS;
    return ANT_SUCCESS;
  }
  if (dstOperation == antEnv_Operation_CreateEndpoint) {
    auto* msg = static_cast<antEnvCreateEndpointMsg*>(this);
    if (msg->protocol != EndpointType_TCP || i.endpoint_count == static_cast<int>(i.endpoints.size())) {
      msg->error = ANT_FAIL;
      return ANT_FAIL;
    }
    msg->moduleRef.index = i.endpoint_count++;
    msg->error = ANT_SUCCESS;
    return ANT_SUCCESS;
  }
  return ANT_FAIL;
}
