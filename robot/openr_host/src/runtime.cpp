// The runtime that stands in for Aperios: objects, lifecycle, CONNECT.CFG wiring,
// the 32 ms cycle against the robot port, and the OPENR API calls.
#include "openr_host/runtime.hpp"

#include <OPENR/OPENRAPI.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "internal.hpp"

namespace openr_host {

int design_count();
int find_primitive(const char* locator);
void close_endpoints(Impl& impl);

namespace {
Runtime* g_current = nullptr;

constexpr const char* kRobot = "OVirtualRobotComm.";
constexpr const char* kSensorService = "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S";
constexpr const char* kImageService = "OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S";
constexpr const char* kEffectorService = "OVirtualRobotComm.Effector.OCommandVectorData.O";

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

std::string data_name(const std::string& service) {  // the third dotted field
  std::stringstream fields(service);
  std::string field;
  for (int i = 0; i < 3 && std::getline(fields, field, '.'); ++i) {
  }
  return field;
}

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
    if (primitive_info(static_cast<OPrimitiveID>(i))->kind != PrimitiveKind::kCamera)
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
    info->type = primitive_info(ids[i])->kind == PrimitiveKind::kJoint ? odataJOINT_VALUE : 0;
    info->primitiveID = ids[i];
    info->numFrames = klopfdog::ers7::kFramesPerUpdate;
    info->frameSize = sizeof(OSensorValue);
    info->dataOffset = info_bytes + i * sizeof(OSensorFrameData);
    info->dataSize = sizeof(OSensorFrameData);
  }
  return vector;
}

OFbkImageVectorData* new_image_vector(Impl& impl, MemoryRegionID* id, std::size_t* bytes) {
  const std::size_t width = klopfdog::ers7::kCameraWidth, height = klopfdog::ers7::kCameraHeight;
  const std::size_t info_bytes = sizeof(ODataVectorInfo) + sizeof(OFbkImageInfo);
  *bytes = info_bytes + width * height * 3;
  *id = impl.allocate(*bytes);
  auto* vector = reinterpret_cast<OFbkImageVectorData*>(impl.memory[*id].get());
  std::memset(vector, 0, *bytes);
  vector->vectorInfo.memRegionID = *id;
  vector->vectorInfo.totalSize = *bytes;
  vector->vectorInfo.type = odataFBKIMAGE_VECTOR;
  vector->vectorInfo.maxNumData = 1;
  vector->vectorInfo.numData = 1;
  OFbkImageInfo* info = vector->GetInfo(ofbkimageLAYER_H);
  info->type = odataFBK_YCrCb;
  info->primitiveID = static_cast<OPrimitiveID>(find_primitive("PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1"));
  info->dataOffset = info_bytes;
  info->dataSize = width * height * 3;
  info->width = width;
  info->height = height;
  return vector;
}

}  // namespace

void Runtime::init() {
  Impl& impl = *impl_;
  for (auto& record : impl.objects) {
    record.object = record.type->make();
    record.object->myOID_.SetAddress(&record);
  }
  for (auto& record : impl.objects) {
    this->record(CallKind::kInit);
    record.object->Init(boot_event());
  }
  // The robot's buffers, made once.
  for (RCRegion*& region : impl.sensor_regions) {
    MemoryRegionID id;
    std::size_t bytes;
    OSensorFrameVectorData* vector = new_sensor_vector(impl, &id, &bytes);
    region = new RCRegion(id, 0, vector, bytes);
  }
  {
    MemoryRegionID id;
    std::size_t bytes;
    OFbkImageVectorData* vector = new_image_vector(impl, &id, &bytes);
    impl.image_region = new RCRegion(id, 0, vector, bytes);
  }
  // CONNECT.CFG: each line "<subject service> <observer service>".
  std::ifstream file(config_.connect_cfg);
  if (!file) throw std::runtime_error("cannot read " + config_.connect_cfg);
  std::string line;
  int line_number = 0;
  while (std::getline(file, line)) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::stringstream words(line);
    std::string subject, observer;
    if (!(words >> subject)) continue;
    const std::string where = config_.connect_cfg + ":" + std::to_string(line_number) + ": ";
    if (!(words >> observer)) throw std::runtime_error(where + "a subject without an observer");
    if (data_name(subject) != data_name(observer)) throw std::runtime_error(where + "the data names differ");
    auto connection = std::make_unique<Connection>();
    const bool robot_subject = starts_with(subject, kRobot);
    const bool robot_observer = starts_with(observer, kRobot);
    if (robot_subject == robot_observer) {
      throw std::runtime_error(where + "the host stand-in wires objects to OVirtualRobotComm only");
    }
    const std::string& own = robot_subject ? observer : subject;
    for (std::size_t o = 0; o < impl.objects.size() && connection->object < 0; ++o) {
      const ObjectType& type = *impl.objects[o].type;
      const int count = robot_subject ? type.observers : type.subjects;
      const char* const* services = robot_subject ? type.observer_services : type.subject_services;
      for (int s = 0; s < count; ++s) {
        if (own != services[s]) continue;
        const auto& registered = impl.objects[o].registered;
        if (std::find(registered.begin(), registered.end(), own) == registered.end()) {
          throw std::runtime_error(where + own + " was not registered in DoInit (REGISTER_ALL_ENTRY)");
        }
        connection->object = static_cast<int>(o);
        connection->service = s;
      }
    }
    if (connection->object < 0) throw std::runtime_error(where + "no object offers " + own);
    OObject& object = *impl.objects[static_cast<std::size_t>(connection->object)].object;
    const ObjectType& type = *impl.objects[static_cast<std::size_t>(connection->object)].type;
    if (subject == kSensorService || subject == kImageService) {
      connection->end =
          subject == kSensorService ? Connection::RobotEnd::kSensor : Connection::RobotEnd::kImage;
      connection->attach(*type.observer_at(object, connection->service));
      (subject == kSensorService ? impl.sensor : impl.image) = connection.get();
    } else if (observer == kEffectorService) {
      connection->end = Connection::RobotEnd::kEffector;
      connection->attach(*type.subject_at(object, connection->service));
      connection->observer_ready = true;  // the effector has room from the start
      impl.effector = connection.get();
    } else {
      throw std::runtime_error(where + "OVirtualRobotComm has no service " +
                               (robot_subject ? subject : observer));
    }
    impl.connections.push_back(std::move(connection));
  }
}

void Runtime::start() {
  for (auto& record : impl_->objects) {
    this->record(CallKind::kStart);
    record.object->Start(boot_event());
  }
}

void Runtime::stop() {
  const OSystemEvent event(oreasonSHUTDOWN, nullptr, 0);
  for (auto& record : impl_->objects) {
    if (record.object == nullptr) continue;
    this->record(CallKind::kStop);
    record.object->Stop(event);
  }
}

void Runtime::destroy() {
  const OSystemEvent event(oreasonSHUTDOWN, nullptr, 0);
  for (auto& record : impl_->objects) {
    if (record.object == nullptr) continue;
    this->record(CallKind::kDestroy);
    record.object->Destroy(event);
  }
  for (auto& record : impl_->objects) {
    delete record.object;
    record.object = nullptr;
  }
}

namespace {

RCRegion* free_region(std::array<RCRegion*, Impl::kSensorRegions>& regions) {
  for (RCRegion* region : regions) {
    if (region->NumberOfReference() == 1) return region;
  }
  return nullptr;
}

// Hands one region to an observer's Notify handler, as the stub would.
void notify(Impl& impl, Connection& connection, RCRegion* region) {
  ObjectRecord& record = impl.objects[static_cast<std::size_t>(connection.object)];
  connection.observer_ready = false;  // one notification per AssertReady
  ONotifyEvent event;
  event.SetIndex(connection.service);
  event.SetNumOfData(1);
  event.SetNumOfNotify(1);
  region->AddReference();
  event.SetData(0, region);
  if (NotifyFn fn = record.type->notify[connection.service]) fn(*record.object, event);
  region->RemoveReference();
}

}  // namespace

void Runtime::cycle() {
  Impl& impl = *impl_;
  poll_network(0);
  // The effector plays the buffer queued for this 32 ms (or holds, if none came).
  RCRegion* playing = nullptr;
  if (impl.effector != nullptr && impl.effector->queued > 0) {
    playing = impl.effector->queue[0];
    impl.effector->queued = 0;
  } else if (impl.effector != nullptr && cycle_ > 0) {
    ++effector_underruns_;
  }
  RCRegion* sensors = free_region(impl.sensor_regions);
  if (sensors == nullptr) sensors = impl.sensor_regions[0];  // an object holds them all: reuse the oldest
  auto* sensor_vector = reinterpret_cast<OSensorFrameVectorData*>(sensors->Base());
  const longword first_frame = static_cast<longword>(cycle_ * klopfdog::ers7::kFramesPerUpdate + 1);
  for (int i = 0; i < static_cast<int>(sensor_vector->vectorInfo.numData); ++i) {
    sensor_vector->GetInfo(i)->frameNumber = first_frame;
  }
  robot_->update(playing != nullptr ? reinterpret_cast<const OCommandVectorData*>(playing->Base()) : nullptr,
                 power_, *sensor_vector);
  if (playing != nullptr) playing->RemoveReference();
  if (impl.sensor != nullptr) {
    if (impl.sensor->observer_ready) {
      notify(impl, *impl.sensor, sensors);
    } else {
      ++sensor_withheld_;
    }
  }
  if (impl.image != nullptr && impl.image->observer_ready && impl.image_region->NumberOfReference() == 1) {
    auto* image = reinterpret_cast<OFbkImageVectorData*>(impl.image_region->Base());
    if (robot_->capture(*image)) {
      image->GetInfo(ofbkimageLAYER_H)->frameNumber = first_frame;
      notify(impl, *impl.image, impl.image_region);
    }
  }
  // The effector has room again: ASSERT-READY to the object's subject.
  if (impl.effector != nullptr && impl.effector->queued < Connection::kEffectorQueue) {
    impl.effector->observer_ready = true;
    ObjectRecord& record = impl.objects[static_cast<std::size_t>(impl.effector->object)];
    if (ReadyFn fn = record.type->ready[impl.effector->service]) {
      fn(*record.object, OReadyEvent(impl.effector->service, objcommCMD_ASSERT_READY));
    }
  }
  ++cycle_;
}

void Runtime::press_pause_button() {
  paused_ = !paused_;
  if (paused_) power_.motor_power = false;  // the button cuts motor power in hardware
}

void Runtime::set_motor_power(bool on) {
  record(on ? CallKind::kMotorPowerOn : CallKind::kMotorPowerOff);
  power_.motor_power = on && !paused_;
}

void Runtime::set_gain(int joint, bool on) {
  record(on ? CallKind::kEnableJointGain : CallKind::kDisableJointGain, joint);
  power_.gain[static_cast<std::size_t>(joint)] = on;
}

int Runtime::bound_port(int robot_port) const {
  for (int i = 0; i < impl_->endpoint_count; ++i) {
    const Endpoint& e = impl_->endpoints[static_cast<std::size_t>(i)];
    if (e.robot_port == robot_port) return e.bound_port;
  }
  return -1;
}

}  // namespace openr_host

// ---- the OPENR API ----

namespace {
openr_host::Runtime& runtime() {
  openr_host::Runtime* r = openr_host::Runtime::current();
  if (r == nullptr) throw std::logic_error("an OPENR call without a host runtime");
  return *r;
}
int joint_of(OPrimitiveID id) {
  const openr_host::PrimitiveInfo* info = openr_host::primitive_info(id);
  return info != nullptr && info->kind == openr_host::PrimitiveKind::kJoint ? info->index : -1;
}
}  // namespace

namespace OPENR {

OStatus OpenPrimitive(const char* locator, OPrimitiveID* primitiveID) {
  const int index = openr_host::find_primitive(locator);
  if (index < 0) return oNOT_FOUND;
  *primitiveID = static_cast<OPrimitiveID>(index);
  return oSUCCESS;
}

OStatus ClosePrimitive(OPrimitiveID) { return oSUCCESS; }

OStatus NewCommandVectorData(size_t numCommands, MemoryRegionID* memID, OCommandVectorData** baseAddr) {
  openr_host::Impl& impl = runtime().impl();
  const std::size_t info_bytes = sizeof(ODataVectorInfo) + numCommands * sizeof(OCommandInfo);
  const std::size_t bytes = info_bytes + numCommands * sizeof(OCommandData);
  const MemoryRegionID id = impl.allocate(bytes);
  auto* vector = reinterpret_cast<OCommandVectorData*>(impl.memory[id].get());
  std::memset(vector, 0, bytes);
  vector->vectorInfo.memRegionID = id;
  vector->vectorInfo.totalSize = bytes;
  vector->vectorInfo.type = odataCOMMAND_VECTOR;
  vector->vectorInfo.maxNumData = numCommands;
  vector->vectorInfo.numData = numCommands;
  for (std::size_t i = 0; i < numCommands; ++i) {
    OCommandInfo* info = vector->GetInfo(static_cast<int>(i));
    info->frameSize = sizeof(OCommandValue);
    info->dataOffset = info_bytes + i * sizeof(OCommandData);
    info->dataSize = sizeof(OCommandData);
  }
  *memID = id;
  *baseAddr = vector;
  return oSUCCESS;
}

OStatus DeleteCommandVectorData(MemoryRegionID memID) {
  runtime().impl().release(memID);
  return oSUCCESS;
}

OStatus SetMotorPower(OPower power) {
  runtime().set_motor_power(power == opowerON);
  return oSUCCESS;
}

OStatus EnableJointGain(OPrimitiveID id) {
  const int joint = joint_of(id);
  if (joint < 0) return oINVALID_PRIMITIVE_ID;
  runtime().set_gain(joint, true);
  return oSUCCESS;
}

OStatus DisableJointGain(OPrimitiveID id) {
  const int joint = joint_of(id);
  if (joint < 0) return oINVALID_PRIMITIVE_ID;
  runtime().set_gain(joint, false);
  return oSUCCESS;
}

OStatus SetJointGain(OPrimitiveID id, word, word, word, word, word, word) {
  const int joint = joint_of(id);
  if (joint < 0) return oINVALID_PRIMITIVE_ID;
  runtime().record(openr_host::CallKind::kSetJointGain, joint);
  return oSUCCESS;
}

OStatus GetPowerStatus(OPowerStatus* status) {
  openr_host::Runtime& r = runtime();
  *status = OPowerStatus();
  status->robotStatus = (r.paused() ? orsbPAUSE : 0u) | (r.power().motor_power ? orsbMOTOR_POWER : 0u) |
                        (r.battery_percent() < 15 ? orsbBATTERY_CAPACITY_LOW : 0u);
  status->remainingCapacity = static_cast<word>(std::clamp(r.battery_percent(), 0, 100));
  status->temperature = static_cast<word>(std::clamp(r.temperature_c() * 100.0, 0.0, 65535.0));
  return oSUCCESS;
}

}  // namespace OPENR
