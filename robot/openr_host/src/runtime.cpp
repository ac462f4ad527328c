// The runtime that stands in for Aperios: objects, lifecycle, CONNECT.CFG wiring,
// the 32 ms cycle against the robot port, and the OPENR API calls.
#include "openr_host/runtime.hpp"

#include <OPENR/OPENRAPI.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "internal.hpp"

namespace openr_host {

void close_endpoints(Impl& impl);

namespace {
Runtime* g_current = nullptr;

OSystemEvent boot_event() { return OSystemEvent(oreasonBOOT, nullptr, 0); }
}  // namespace

const char* call_name(CallKind kind) {
  static const char* const kNames[] = {"Init",
                                       "Start",
                                       "Stop",
                                       "Destroy",
                                       "SetMotorPower(on)",
                                       "SetMotorPower(off)",
                                       "SetJointGain",
                                       "EnableJointGain",
                                       "DisableJointGain",
                                       "command buffer"};
  return kNames[static_cast<int>(kind)];
}

MemoryRegionID Impl::allocate(std::size_t bytes) {
  memory.push_back(std::make_unique<unsigned char[]>(bytes));
  return static_cast<MemoryRegionID>(memory.size() - 1);
}

void Impl::release(MemoryRegionID id) {
  if (id < memory.size()) memory[id].reset();
}

int Impl::object_of(const OID& oid) const {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (oid.GetAddress() == &objects[i]) return static_cast<int>(i);
  }
  return -1;
}

Runtime::Runtime(RuntimeConfig config, OVirtualRobotComm& robot)
    : config_(std::move(config)), robot_(&robot), impl_(std::make_unique<Impl>()) {
  if (g_current != nullptr) throw std::logic_error("one OPEN-R host runtime at a time");
  g_current = this;
  calls_.reserve(config_.call_log_capacity);
  impl_->objects.reserve(8);
  impl_->live_regions.reserve(256);  // regions are made at start-up; a frame adds none
}

Runtime::~Runtime() {
  if (!impl_->objects.empty() && impl_->objects.front().object != nullptr) {
    stop();
    destroy();
  }
  close_endpoints(*impl_);
  for (RCRegion*& region : impl_->sensor_regions) {
    if (region != nullptr) region->RemoveReference();
  }
  if (impl_->image_region != nullptr) impl_->image_region->RemoveReference();
  for (auto& connection : impl_->connections) {
    for (int i = 0; i < connection->queued; ++i)
      connection->queue[static_cast<std::size_t>(i)]->RemoveReference();
    for (int i = 0; i < connection->buffered; ++i)
      connection->buffer[static_cast<std::size_t>(i)]->RemoveReference();
  }
  if (impl_->mic.region != nullptr) impl_->mic.region->RemoveReference();
  impl_->mic.region = nullptr;
  // Regions the objects kept to the end go with the runtime, as Aperios frees them.
  for (const std::vector<RCRegion*> left = impl_->live_regions; RCRegion * region : left) {
    for (int n = std::max(1, region->NumberOfReference()); n > 0; --n) region->RemoveReference();
  }
  g_current = nullptr;
}

Runtime* Runtime::current() { return g_current; }

void Runtime::record(CallKind kind, int joint) {
  if (calls_.size() < calls_.capacity()) calls_.push_back({kind, joint, cycle_});
}

void Runtime::add_object(const ObjectType& type) {
  ObjectRecord record;
  record.type = &type;
  impl_->objects.push_back(std::move(record));
}

OObject* Runtime::object(std::string_view name) const {
  for (const auto& record : impl_->objects) {
    if (name == record.type->name) return record.object;
  }
  return nullptr;
}

namespace {

// Lays out a sensor frame vector with one entry per sensor primitive of the design.
OSensorFrameVectorData* new_sensor_vector(Impl& impl, MemoryRegionID* id, std::size_t* bytes) {
  std::vector<OPrimitiveID> ids;
  for (int i = 0; i < design_count(); ++i) {
    const PrimitiveKind kind = primitive_info(static_cast<OPrimitiveID>(i))->kind;
    if (kind == PrimitiveKind::kJoint || kind == PrimitiveKind::kSensor)
      ids.push_back(static_cast<OPrimitiveID>(i));
  }
  const std::size_t n = ids.size();
  const std::size_t info_bytes = sizeof(ODataVectorInfo) + n * sizeof(OSensorFrameInfo);
  *bytes = info_bytes + n * sizeof(OSensorFrameData);
  *id = impl.allocate(*bytes);
  auto* vector = reinterpret_cast<OSensorFrameVectorData*>(impl.memory[*id].get());
  std::memset(vector, 0, *bytes);
  vector->vectorInfo.memRegionID = *id;
  vector->vectorInfo.totalSize = *bytes;
  vector->vectorInfo.type = odataSENSOR_FRAME_VECTOR;
  vector->vectorInfo.maxNumData = n;
  vector->SetNumData(n);
  for (std::size_t i = 0; i < n; ++i) {
    OSensorFrameInfo* info = vector->GetInfo(static_cast<int>(i));
    info->type = sensor_data_type(*primitive_info(ids[i]));
    info->primitiveID = ids[i];
    info->numFrames = klopfdog::ers7::kFramesPerUpdate;
    info->frameSize = sizeof(OSensorValue);
    info->dataOffset = info_bytes + i * sizeof(OSensorFrameData);
    info->dataSize = sizeof(OSensorFrameData);
  }
  return vector;
}

// The robot's buffers, made once: the sensor vectors and the camera's image vector.
void make_robot_buffers(Impl& impl) {
  for (RCRegion*& region : impl.sensor_regions) {
    MemoryRegionID id;
    std::size_t bytes;
    OSensorFrameVectorData* vector = new_sensor_vector(impl, &id, &bytes);
    region = new RCRegion(id, 0, vector, bytes);
  }
  MemoryRegionID id;
  std::size_t bytes;
  OFbkImageVectorData* vector = new_image_vector(
      impl, static_cast<OPrimitiveID>(find_primitive("PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1")), &id, &bytes);
  impl.image_region = new RCRegion(id, 0, vector, bytes);
}

// Ties a connection's end at an object to the subject or observer the object registered
// in its DoInit; `at` is the CONNECT.CFG line for the error.
void wire_object_end(Impl& impl, Connection& connection, const WireEnd& end, const std::string& name,
                     bool subject, const std::string& at) {
  ObjectRecord& record = impl.objects[static_cast<std::size_t>(end.object)];
  const auto& registered = record.registered;
  if (std::find(registered.begin(), registered.end(), name) == registered.end())
    throw StickError(at + name + " was not registered in DoInit (REGISTER_ALL_ENTRY)");
  if (subject) {
    connection.subject_at = record.type->subject_at(*record.object, end.service);
    if (connection.subject_at == nullptr) throw StickError(at + name + ": the object has no such subject");
  } else {
    connection.observer_at = record.type->observer_at(*record.object, end.service);
    if (connection.observer_at == nullptr) throw StickError(at + name + ": the object has no such observer");
  }
}

// A connection with a system service at one end: the object's end is the other, and the
// service lists it (in CONNECT.CFG's order).
void wire_system_end(Impl& impl, Connection& connection, const Wire& wire) {
  const bool system_observes = !wire.subject.is_system();
  const WireEnd& system = system_observes ? wire.observer : wire.subject;
  const WireEnd& own = system_observes ? wire.subject : wire.observer;
  connection.end = system.system;
  connection.object = own.object;
  connection.service = own.service;
  // The effector and the speaker have room from the start.
  if (system_observes) connection.observer_ready = true;
  impl.system[static_cast<std::size_t>(system.system)].push_back(&connection);
}

// One line of CONNECT.CFG as a connection: each end an object's subject or observer or a
// system service; several connections may share either end.
void add_connection(Impl& impl, const Wire& wire, const std::string& connect_cfg) {
  const std::string at = connect_cfg + ":" + std::to_string(wire.line) + ": ";
  auto connection = std::make_unique<Connection>();
  connection->subject = wire.subject;
  connection->observer = wire.observer;
  connection->line = wire.line;
  if (!wire.subject.is_system())
    wire_object_end(impl, *connection, wire.subject, wire.subject_name, true, at);
  if (!wire.observer.is_system())
    wire_object_end(impl, *connection, wire.observer, wire.observer_name, false, at);
  if (wire.subject.is_system() || wire.observer.is_system()) wire_system_end(impl, *connection, wire);
  impl.connections.push_back(std::move(connection));
}

}  // namespace

void Runtime::init() {
  Impl& impl = *impl_;
  // CONNECT.CFG is read and checked against the objects' stubs before any object runs.
  std::vector<const ObjectType*> types;
  for (const auto& record : impl.objects) types.push_back(record.type);
  const std::vector<Wire> wires = read_connect_cfg(config_.connect_cfg, types);
  impl.messages.reserve(256);
  impl.delivering.reserve(256);
  for (std::size_t o = 0; o < impl.objects.size(); ++o) {
    ObjectRecord& record = impl.objects[o];
    InObject in(impl, static_cast<int>(o));
    record.object = record.type->make();
    record.object->myOID_.SetAddress(&record);
  }
  for (std::size_t o = 0; o < impl.objects.size(); ++o) {
    InObject in(impl, static_cast<int>(o));
    this->record(CallKind::kInit);
    impl.objects[o].object->Init(boot_event());
  }
  make_robot_buffers(impl);
  for (const Wire& wire : wires) add_connection(impl, wire, config_.connect_cfg);
}

void Runtime::start() {
  Impl& impl = *impl_;
  for (std::size_t o = 0; o < impl.objects.size(); ++o) {
    InObject in(impl, static_cast<int>(o));
    this->record(CallKind::kStart);
    impl.objects[o].object->Start(boot_event());
  }
  dispatch_messages(impl);  // what the objects said to each other in DoStart
}

void Runtime::stop() {
  const OSystemEvent event(oreasonSHUTDOWN, nullptr, 0);
  Impl& impl = *impl_;
  for (std::size_t o = 0; o < impl.objects.size(); ++o) {
    if (impl.objects[o].object == nullptr) continue;
    InObject in(impl, static_cast<int>(o));
    this->record(CallKind::kStop);
    impl.objects[o].object->Stop(event);
  }
  dispatch_messages(impl);
}

void Runtime::destroy() {
  const OSystemEvent event(oreasonSHUTDOWN, nullptr, 0);
  Impl& impl = *impl_;
  // Messages still queued go nowhere: drop them and their regions.
  for (const Message& m : impl.messages) {
    for (int i = 0; i < m.count; ++i) m.regions[static_cast<std::size_t>(i)]->RemoveReference();
  }
  impl.messages.clear();
  for (std::size_t o = 0; o < impl.objects.size(); ++o) {
    if (impl.objects[o].object == nullptr) continue;
    InObject in(impl, static_cast<int>(o));
    this->record(CallKind::kDestroy);
    impl.objects[o].object->Destroy(event);
  }
  for (auto& connection : impl.connections) {  // the objects' subjects and observers go with them
    connection->subject_at = nullptr;
    connection->observer_at = nullptr;
  }
  for (std::size_t o = 0; o < impl.objects.size(); ++o) {
    InObject in(impl, static_cast<int>(o));
    delete impl.objects[o].object;
    impl.objects[o].object = nullptr;
  }
  // What the objects made with NEW_ALL_SUBJECT_AND_OBSERVER and did not delete themselves.
  for (const std::vector<OSubject*> left = impl.live_subjects; OSubject * subject : left) delete subject;
  for (const std::vector<OObserver*> left = impl.live_observers; OObserver * observer : left) delete observer;
}

int Runtime::bound_port(int robot_port) const {
  for (int i = 0; i < impl_->endpoint_count; ++i) {
    const Endpoint& e = impl_->endpoints[static_cast<std::size_t>(i)];
    if (e.robot_port == robot_port) return e.bound_port;
  }
  return -1;
}

}  // namespace openr_host
