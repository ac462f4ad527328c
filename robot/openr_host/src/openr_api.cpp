// The OPENR:: API (OPENRAPI.h) on the host, and the power status behind it.
//
// Sources, Sony's Level2 Reference Guide, chapter 5 unless noted:
// - NewCommandVectorData / NewSoundVectorData / NewCdtVectorData: vectorInfo.numData
//   starts at 0 (SetNumData sets it); the element array begins 192 bytes in
//   (ODataVectorInfo, 4.1); an OCommandData is 128 bytes of 16 frames of 8 (4.2).
// - EnableJointGain: the gain becomes effective; values reach the servo only through a
//   later SetJointGain or SetDefaultJointGain. DisableJointGain: the gain becomes 0 and
//   ineffective. SetJointGain / SetDefaultJointGain on an ineffective gain set nothing and
//   return oGAIN_DISABLED. GetJointGain / GetDefaultJointGain return zeros unless they
//   succeed. oprimitiveID_UNDEF means every joint opened with OpenPrimitive.
// - Model Information for ERS-7 2.2: the standard gains (our default gains) per joint.
// - GetJointValue / GetSensorValue: the current value, here the latest 8 ms sample.
// - GetPowerStatus: remainingCapacity in %, temperature in 0.1 K (0..500.0 K), voltage
//   mV, current mA; robotStatus bits orsb*.
// - ObservePowerStatus: for robotStatus and batteryStatus, each bit set in notifyStatus
//   notifies on its rising and falling edge; remainingCapacity, temperature, timeDif,
//   volume: opso*_NOTIFY_EVERY_CHANGE on each change, opso*_NOT_NOTIFY never, any other
//   value when the parameter becomes that value. The entry receives an
//   OPowerStatusMessage (OPENRMessages.h; Sony's PowerMonitor sample).
// - Shutdown: sets the boot condition and starts the shutdown (here: the run ends).
// - NewSyncKey: at most 8 keys at a time, then ovrsynckeyUNDEF and oNO_SYNC_KEY.
#include <OPENR/OPENRAPI.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/OSyslog.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "internal.hpp"
#include "openr_host/memory_stick.hpp"

namespace openr_host {

namespace {

// Model Information for ERS-7 2.2, standard values: PGAIN IGAIN DGAIN PSHIFT ISHIFT DSHIFT,
// in ers7::Joint order.
constexpr std::uint16_t kStandardGain[klopfdog::ers7::kJointCount][6] = {
    {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F}, {0x14, 0x04, 0x01, 0x0E, 0x02, 0x0F},  // r2 c1, c2
    {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F}, {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F},  // r2 c3, r4 c1
    {0x14, 0x04, 0x01, 0x0E, 0x02, 0x0F}, {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F},  // r4 c2, c3
    {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F}, {0x14, 0x04, 0x01, 0x0E, 0x02, 0x0F},  // r3 c1, c2
    {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F}, {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F},  // r3 c3, r5 c1
    {0x14, 0x04, 0x01, 0x0E, 0x02, 0x0F}, {0x1C, 0x08, 0x01, 0x0E, 0x02, 0x0F},  // r5 c2, c3
    {0x0A, 0x04, 0x02, 0x0E, 0x02, 0x0F}, {0x08, 0x02, 0x04, 0x0E, 0x02, 0x0F},  // neck tilt1, pan
    {0x08, 0x04, 0x02, 0x0E, 0x02, 0x0F}, {0x0A, 0x04, 0x04, 0x0E, 0x02, 0x0F},  // neck tilt2, tail tilt
    {0x0A, 0x04, 0x04, 0x0E, 0x02, 0x0F}, {0x08, 0x00, 0x04, 0x0E, 0x02, 0x0F},  // tail pan, mouth
};

}  // namespace

std::array<JointGain, klopfdog::ers7::kJointCount> standard_gains() {
  std::array<JointGain, klopfdog::ers7::kJointCount> gains{};
  for (int j = 0; j < klopfdog::ers7::kJointCount; ++j) {
    const auto& s = kStandardGain[j];
    gains[static_cast<std::size_t>(j)].set_values(s[0], s[1], s[2], s[3], s[4], s[5]);
  }
  return gains;
}

// The temperature in OPowerStatus's unit, 0.1 K.
word temperature_decikelvin(double celsius) {
  return static_cast<word>(std::clamp((celsius + 273.15) * 10.0 + 0.5, 0.0, 5000.0));
}

OPowerStatus Runtime::power_status() const {
  OPowerStatus status;
  const int percent = std::clamp(battery_percent_, 0, 100);
  status.robotStatus = (paused_ ? orsbPAUSE : 0u) | (power_.motor_power ? orsbMOTOR_POWER : 0u) |
                       orsbBATTERY_CONNECTED | orsbOPEN_R_POWER_GOOD |
                       (percent < 15 ? orsbBATTERY_CAPACITY_LOW : 0u) |
                       (percent >= 100 ? orsbBATTERY_CAPACITY_FULL : 0u);
  status.batteryStatus = obsbDISCHARGING | obsbINITIALIZED | (percent >= 100 ? obsbFULLY_CHARGED : 0u);
  status.remainingCapacity = static_cast<word>(percent);
  status.temperature = temperature_decikelvin(temperature_c_);
  status.timeDif = 0;  // the host's clock is UTC
  return status;
}

bool Runtime::shutdown_requested() const { return impl_->shutdown_requested; }

std::int64_t Runtime::frames() const { return impl_->frame_number; }

void Runtime::press_pause_button() {
  paused_ = !paused_;
  if (paused_) power_.motor_power = false;  // the button cuts motor power in hardware
}

void Runtime::set_motor_power(bool on) {
  record(on ? CallKind::kMotorPowerOn : CallKind::kMotorPowerOff);
  power_.motor_power = on && !paused_;
}

namespace {

bool word_matches(word watch, word before, word now, word every, word never) {
  if (watch == never || before == now) return false;
  return watch == every || now == watch;
}

// What of `watch` the change from `before` to `now` notifies.
bool power_change_notifies(const OPowerStatus& watch, const OPowerStatus& before, const OPowerStatus& now) {
  if ((before.robotStatus ^ now.robotStatus) & watch.robotStatus) return true;
  if ((before.batteryStatus ^ now.batteryStatus) & watch.batteryStatus) return true;
  if (word_matches(watch.remainingCapacity, before.remainingCapacity, now.remainingCapacity,
                   opsoREMAINING_CAPACITY_NOTIFY_EVERY_CHANGE, opsoREMAINING_CAPACITY_NOT_NOTIFY))
    return true;
  if (word_matches(watch.temperature, before.temperature, now.temperature,
                   opsoTEMPERATURE_NOTIFY_EVERY_CHANGE, opsoTEMPERATURE_NOT_NOTIFY))
    return true;
  if (watch.timeDif != opsoTIME_DIF_NOT_NOTIFY && before.timeDif != now.timeDif &&
      (watch.timeDif == opsoTIME_DIF_NOTIFY_EVERY_CHANGE || now.timeDif == watch.timeDif))
    return true;
  if (watch.volume != opsoVOLUME_NOT_NOTIFY && before.volume != now.volume &&
      (watch.volume == opsoVOLUME_NOTIFY_EVERY_CHANGE || now.volume == watch.volume))
    return true;
  return false;
}

}  // namespace

void Runtime::watch_power() {
  Impl& impl = *impl_;
  const OPowerStatus now = power_status();
  const OPowerStatus before = impl.last_power;
  impl.last_power = now;
  for (int i = 0; i < impl.power_observer_count; ++i) {
    const Impl::PowerObserver observer = impl.power_observers[static_cast<std::size_t>(i)];
    if (!power_change_notifies(observer.watch, before, now)) continue;
    ObjectRecord& record = impl.objects[static_cast<std::size_t>(observer.object)];
    for (int e = 0; e < record.type->extras; ++e) {
      if (record.type->extra_selectors[e] != observer.selector || record.type->extra[e] == nullptr) continue;
      OPowerStatusMessage message(now);
      InObject in(impl, observer.object);
      record.type->extra[e](*record.object, &message);
    }
  }
}

}  // namespace openr_host

// ---- OPowerStatus, OBootCondition ----

OPowerStatus::OPowerStatus()
    : robotStatus(0),
      batteryStatus(0),
      remainingCapacity(0),
      temperature(0),
      fullyChargedCapacity(0),
      voltage(0),
      current(0),
      timeDif(0),
      volume(0) {}

OPowerStatus::OPowerStatus(longword rs, word bs, word rc, word tmpr, word fc, word vlt, word crnt, sbyte td,
                           byte vlm)
    : robotStatus(rs),
      batteryStatus(bs),
      remainingCapacity(rc),
      temperature(tmpr),
      fullyChargedCapacity(fc),
      voltage(vlt),
      current(static_cast<sword>(crnt)),
      timeDif(td),
      volume(vlm) {}

OPowerStatus::OPowerStatus(const OPowerStatus& ps) = default;
OPowerStatus& OPowerStatus::operator=(const OPowerStatus& ps) = default;

// Set leaves the capacity, voltage and current as they are.
void OPowerStatus::Set(longword rs, word bs, word rc, word tp, sbyte td, byte v) {
  *this = OPowerStatus(rs, bs, rc, tp, fullyChargedCapacity, voltage, static_cast<word>(current), td, v);
}

void OPowerStatus::Print() const {
  osysprint("robotStatus %08x batteryStatus %04x remainingCapacity %u%% temperature %u.%u K\n",
            static_cast<unsigned>(robotStatus), static_cast<unsigned>(batteryStatus),
            static_cast<unsigned>(remainingCapacity), static_cast<unsigned>(temperature / 10),
            static_cast<unsigned>(temperature % 10));
}

void OPowerStatus::PrintDetail() const {
  Print();
  osysprint("fullyChargedCapacity %u mAh voltage %u mV current %d mA timeDif %d volume %u\n",
            static_cast<unsigned>(fullyChargedCapacity), static_cast<unsigned>(voltage),
            static_cast<int>(current), static_cast<int>(timeDif), static_cast<unsigned>(volume));
}

OBootCondition::OBootCondition() : bitmap(0), bootTime(0), bootTimeType(obcbttRELATIVE), vibrationLevel(0) {}
OBootCondition::OBootCondition(word bm)
    : bitmap(bm), bootTime(0), bootTimeType(obcbttRELATIVE), vibrationLevel(0) {}
OBootCondition::OBootCondition(word bm, time_t bt, longword btt)
    : bitmap(bm), bootTime(bt), bootTimeType(btt), vibrationLevel(0) {}
OBootCondition::OBootCondition(word bm, time_t bt, longword btt, byte vl)
    : bitmap(bm), bootTime(bt), bootTimeType(btt), vibrationLevel(vl) {}
OBootCondition::OBootCondition(const OBootCondition& bc) = default;
OBootCondition& OBootCondition::operator=(const OBootCondition& bc) = default;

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

// Runs `fn(joint)` on the joint `id` names, or on every opened joint for oprimitiveID_UNDEF.
// oINVALID_PRIMITIVE_ID when `id` is neither; else the last non-success status, if any.
template <typename Fn>
OStatus for_joints(OPrimitiveID id, Fn fn) {
  if (id == oprimitiveID_UNDEF) {
    OStatus status = oSUCCESS;
    const auto& opened = runtime().impl().joint_opened;
    for (int j = 0; j < klopfdog::ers7::kJointCount; ++j) {
      if (!opened[static_cast<std::size_t>(j)]) continue;
      const OStatus s = fn(j);
      if (s != oSUCCESS) status = s;
    }
    return status;
  }
  const int joint = joint_of(id);
  if (joint < 0) return oINVALID_PRIMITIVE_ID;
  return fn(joint);
}

// The latest sample of primitive `id`'s entry in the sensor vector; nullptr if none.
const OSensorValue* latest_sample(OPrimitiveID id) {
  openr_host::Runtime& r = runtime();
  openr_host::Impl& impl = r.impl();
  if (impl.latest_sensors == nullptr) {
    // Nothing played yet: the robot as it stands.
    if (impl.sensor_regions[0] == nullptr) return nullptr;
    auto* vector = reinterpret_cast<OSensorFrameVectorData*>(impl.sensor_regions[0]->Base());
    r.robot().write_sample(*vector, 0);
    impl.latest_sensors = vector;
    impl.latest_sample = 0;
  }
  OSensorFrameVectorData& vector = *impl.latest_sensors;
  for (std::size_t i = 0; i < vector.vectorInfo.numData; ++i) {
    if (vector.GetInfo(static_cast<int>(i))->primitiveID == id)
      return &vector.GetData(static_cast<int>(i))->frame[impl.latest_sample];
  }
  return nullptr;
}

void put_gain(const openr_host::JointGain& g, word* pg, word* ig, word* dg, word* ps, word* is, word* ds) {
  if (pg != nullptr) *pg = g.p;
  if (ig != nullptr) *ig = g.i;
  if (dg != nullptr) *dg = g.d;
  if (ps != nullptr) *ps = g.p_shift;
  if (is != nullptr) *is = g.i_shift;
  if (ds != nullptr) *ds = g.d_shift;
}

// A gain call on one joint: recorded, and the gain it changes.
openr_host::JointGain& recorded_gain(openr_host::CallKind kind, int joint) {
  openr_host::Runtime& r = runtime();
  r.record(kind, joint);
  return r.power_state().gain[static_cast<std::size_t>(joint)];
}

template <typename Vector>
Vector* new_vector(std::size_t elements, std::size_t info_size, std::size_t data_size, ODataType type,
                   MemoryRegionID* memID) {
  openr_host::Impl& impl = runtime().impl();
  const std::size_t info_bytes = sizeof(ODataVectorInfo) + elements * info_size;
  const std::size_t bytes = info_bytes + elements * data_size;
  const MemoryRegionID id = impl.allocate(bytes);
  auto* vector = reinterpret_cast<Vector*>(impl.memory[id].get());
  std::memset(vector, 0, bytes);
  vector->vectorInfo.memRegionID = id;
  vector->vectorInfo.totalSize = bytes;
  vector->vectorInfo.type = type;
  vector->vectorInfo.infoOffset = sizeof(ODataVectorInfo);
  vector->vectorInfo.infoSize = elements * info_size;
  vector->vectorInfo.maxNumData = elements;
  vector->vectorInfo.numData = 0;  // SetNumData says how many are valid
  *memID = id;
  return vector;
}

// A vector of `elements` entries of one kind of frame (command or sensor): each entry's
// info says where its data lies, one fixed-size data block after another.
template <typename Vector, typename Info, typename Data, typename Frame>
Vector* new_frame_vector(std::size_t elements, ODataType type, MemoryRegionID* memID) {
  auto* vector = new_vector<Vector>(elements, sizeof(Info), sizeof(Data), type, memID);
  const std::size_t info_bytes = sizeof(ODataVectorInfo) + elements * sizeof(Info);
  for (std::size_t i = 0; i < elements; ++i) {
    Info* info = vector->GetInfo(static_cast<int>(i));
    info->frameSize = sizeof(Frame);
    info->dataOffset = info_bytes + i * sizeof(Data);
    info->dataSize = sizeof(Data);
  }
  return vector;
}

}  // namespace

namespace OPENR {

OStatus OpenPrimitive(const char* locator, OPrimitiveID* primitiveID) {
  const int index = openr_host::find_primitive(locator);
  if (index < 0) return oNOT_FOUND;
  *primitiveID = static_cast<OPrimitiveID>(index);
  const int joint = joint_of(*primitiveID);
  if (joint >= 0) runtime().impl().joint_opened[static_cast<std::size_t>(joint)] = true;
  return oSUCCESS;
}

OStatus ClosePrimitive(OPrimitiveID primitiveID) {
  if (openr_host::primitive_info(primitiveID) == nullptr) return oINVALID_PRIMITIVE_ID;
  return oSUCCESS;
}

// Camera, speaker and microphone settings are accepted and not modelled.
OStatus ControlPrimitive(OPrimitiveID primitiveID, OPrimitiveRequest, void*, size_t, void*, size_t) {
  if (openr_host::primitive_info(primitiveID) == nullptr) return oINVALID_PRIMITIVE_ID;
  return oSUCCESS;
}

OStatus NewCommandVectorData(size_t numCommands, MemoryRegionID* memID, OCommandVectorData** baseAddr) {
  *baseAddr = new_frame_vector<OCommandVectorData, OCommandInfo, OCommandData, OCommandValue>(
      numCommands, odataCOMMAND_VECTOR, memID);
  return oSUCCESS;
}

OStatus DeleteCommandVectorData(MemoryRegionID memID) {
  runtime().impl().release(memID);
  return oSUCCESS;
}

OStatus NewSoundVectorData(size_t numSounds, size_t dataSize, MemoryRegionID* memID,
                           OSoundVectorData** baseAddr) {
  auto* vector =
      new_vector<OSoundVectorData>(numSounds, sizeof(OSoundInfo), dataSize, odataSOUND_VECTOR, memID);
  const std::size_t info_bytes = sizeof(ODataVectorInfo) + numSounds * sizeof(OSoundInfo);
  for (std::size_t i = 0; i < numSounds; ++i) {
    OSoundInfo* info = vector->GetInfo(static_cast<int>(i));
    info->dataOffset = info_bytes + i * dataSize;
    info->maxDataSize = dataSize;
    info->format = osoundformatPCM;
    info->channel = osoundchannelMONO;
    info->samplingRate = 16000;
    info->bitsPerSample = 16;
  }
  *baseAddr = vector;
  return oSUCCESS;
}

OStatus DeleteSoundVectorData(MemoryRegionID memID) {
  openr_host::Impl& impl = runtime().impl();
  if (memID >= impl.memory.size() || !impl.memory[memID]) return oINVALID_ARG;
  impl.release(memID);
  return oSUCCESS;
}

OStatus EnableJointGain(OPrimitiveID primitiveID) {
  return for_joints(primitiveID, [](int joint) {
    openr_host::JointGain& g = recorded_gain(openr_host::CallKind::kEnableJointGain, joint);
    g.touched = true;
    g.enabled = true;
    return oSUCCESS;
  });
}

OStatus DisableJointGain(OPrimitiveID primitiveID) {
  return for_joints(primitiveID, [](int joint) {
    openr_host::JointGain& g = recorded_gain(openr_host::CallKind::kDisableJointGain, joint);
    g = openr_host::JointGain{};
    g.touched = true;
    return oSUCCESS;
  });
}

OStatus SetJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps, word is, word ds) {
  return for_joints(primitiveID, [=](int joint) {
    openr_host::JointGain& g = recorded_gain(openr_host::CallKind::kSetJointGain, joint);
    if (!g.enabled) return oGAIN_DISABLED;
    g.set_values(pg, ig, dg, ps, is, ds);
    return oSUCCESS;
  });
}

OStatus RegisterDefaultJointGain(OPrimitiveID primitiveID, word pg, word ig, word dg, word ps, word is,
                                 word ds) {
  return for_joints(primitiveID, [=](int joint) {
    openr_host::JointGain& g = runtime().impl().default_gain[static_cast<std::size_t>(joint)];
    g.set_values(pg, ig, dg, ps, is, ds);
    return oSUCCESS;
  });
}

OStatus SetDefaultJointGain(OPrimitiveID primitiveID) {
  return for_joints(primitiveID, [](int joint) {
    openr_host::Runtime& r = runtime();
    const openr_host::JointGain& d = r.impl().default_gain[static_cast<std::size_t>(joint)];
    return SetJointGain(static_cast<OPrimitiveID>(joint), d.p, d.i, d.d, d.p_shift, d.i_shift, d.d_shift);
  });
}

OStatus GetJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps, word* is, word* ds) {
  put_gain(openr_host::JointGain{}, pg, ig, dg, ps, is, ds);
  const int joint = joint_of(primitiveID);
  if (joint < 0) return oINVALID_PRIMITIVE_ID;
  const openr_host::JointGain& g = runtime().power().gain[static_cast<std::size_t>(joint)];
  if (!g.enabled) return oGAIN_DISABLED;
  put_gain(g, pg, ig, dg, ps, is, ds);
  return oSUCCESS;
}

OStatus GetDefaultJointGain(OPrimitiveID primitiveID, word* pg, word* ig, word* dg, word* ps, word* is,
                            word* ds) {
  put_gain(openr_host::JointGain{}, pg, ig, dg, ps, is, ds);
  const int joint = joint_of(primitiveID);
  if (joint < 0) return oFAIL;
  put_gain(runtime().impl().default_gain[static_cast<std::size_t>(joint)], pg, ig, dg, ps, is, ds);
  return oSUCCESS;
}

OStatus GetJointValue(OPrimitiveID primitiveID, OJointValue* value) {
  if (joint_of(primitiveID) < 0) return oINVALID_PRIMITIVE_ID;
  const OSensorValue* sample = latest_sample(primitiveID);
  if (sample == nullptr) return oINVALID_PRIMITIVE_ID;
  *value = *reinterpret_cast<const OJointValue*>(sample);
  return oSUCCESS;
}

OStatus GetSensorValue(OPrimitiveID primitiveID, OSensorValue* value) {
  const openr_host::PrimitiveInfo* info = openr_host::primitive_info(primitiveID);
  if (info == nullptr || info->kind != openr_host::PrimitiveKind::kSensor) return oINVALID_PRIMITIVE_ID;
  const OSensorValue* sample = latest_sample(primitiveID);
  if (sample == nullptr) return oINVALID_PRIMITIVE_ID;
  *value = *sample;
  return oSUCCESS;
}

// Synchronisation keys are handed out and honoured as "start now": every vector plays
// as it arrives (not modelled).
OStatus NewSyncKey(OVRSyncKey* key) {
  openr_host::Impl& impl = runtime().impl();
  for (int k = 0; k < 8; ++k) {
    if ((impl.sync_keys & (1u << k)) != 0) continue;
    impl.sync_keys |= 1u << k;
    *key = static_cast<OVRSyncKey>(k);
    return oSUCCESS;
  }
  *key = ovrsynckeyUNDEF;
  return oNO_SYNC_KEY;
}

OStatus CancelSyncKey(OVRSyncKey key) {
  openr_host::Impl& impl = runtime().impl();
  if (key >= 8 || (impl.sync_keys & (1u << key)) == 0) return oINVALID_SYNC_KEY;
  impl.sync_keys &= ~(1u << key);
  return oSUCCESS;
}

OStatus DivideSyncKey(OVRSyncKey key, OVRSyncKey* key1, OVRSyncKey* key2) {
  openr_host::Impl& impl = runtime().impl();
  if (key >= 8 || (impl.sync_keys & (1u << key)) == 0) return oFAIL;
  *key1 = key;
  *key2 = key;
  return oSUCCESS;
}

OStatus NewCdtVectorData(MemoryRegionID* memID, OCdtVectorData** baseAddr) {
  openr_host::Impl& impl = runtime().impl();
  const MemoryRegionID id = impl.allocate(sizeof(OCdtVectorData));
  auto* vector = reinterpret_cast<OCdtVectorData*>(impl.memory[id].get());
  std::memset(vector, 0, sizeof(OCdtVectorData));
  vector->vectorInfo.memRegionID = id;
  vector->vectorInfo.totalSize = sizeof(OCdtVectorData);
  vector->vectorInfo.type = odataCDT_VECTOR;
  vector->vectorInfo.maxNumData = ocdtNUM_CHANNELS;
  *memID = id;
  *baseAddr = vector;
  return oSUCCESS;
}

OStatus DeleteCdtVectorData(MemoryRegionID memID) {
  runtime().impl().release(memID);
  return oSUCCESS;
}

// Colour detection is not modelled: the table is checked and kept nowhere.
OStatus SetCdtVectorData(MemoryRegionID memID) {
  openr_host::Impl& impl = runtime().impl();
  if (memID >= impl.memory.size() || !impl.memory[memID]) return oFAIL;
  const auto* vector = reinterpret_cast<const OCdtVectorData*>(impl.memory[memID].get());
  if (vector->vectorInfo.type != odataCDT_VECTOR) return oINVALID_DATA_TYPE;
  return oSUCCESS;
}

OStatus SetMotorPower(OPower power) {
  runtime().set_motor_power(power == opowerON);
  return oSUCCESS;
}

OStatus Shutdown(const OBootCondition& bootCondition) {
  openr_host::Impl& impl = runtime().impl();
  impl.boot_condition = bootCondition;
  impl.shutdown_requested = true;
  return oSUCCESS;
}

OStatus GetBootCondition(OBootCondition* bootCondition) {
  *bootCondition = OBootCondition(obcbPAUSE_SW);  // the emulated dog is started as with its button
  return oSUCCESS;
}

OStatus GetPowerStatus(OPowerStatus* powerStatus) {
  *powerStatus = runtime().power_status();
  return oSUCCESS;
}

OStatus ObservePowerStatus(const OPowerStatus& notifyStatus, const OServiceEntry& entry) {
  openr_host::Impl& impl = runtime().impl();
  const int object = impl.object_of(entry.oid);
  if (object < 0) return oFAIL;
  for (int i = 0; i < impl.power_observer_count; ++i) {
    auto& o = impl.power_observers[static_cast<std::size_t>(i)];
    if (o.object == object && o.selector == entry.selector) {
      o.watch = notifyStatus;
      return oSUCCESS;
    }
  }
  if (impl.power_observer_count == static_cast<int>(impl.power_observers.size())) return oFAIL;
  auto& o = impl.power_observers[static_cast<std::size_t>(impl.power_observer_count++)];
  o.object = object;
  o.selector = entry.selector;
  o.watch = notifyStatus;
  if (impl.power_observer_count == 1) impl.last_power = runtime().power_status();
  return oSUCCESS;
}

OStatus UnobservePowerStatus(const OServiceEntry& entry) {
  openr_host::Impl& impl = runtime().impl();
  const int object = impl.object_of(entry.oid);
  for (int i = 0; i < impl.power_observer_count; ++i) {
    const auto& o = impl.power_observers[static_cast<std::size_t>(i)];
    if (o.object != object || o.selector != entry.selector) continue;
    for (int j = i + 1; j < impl.power_observer_count; ++j)
      impl.power_observers[static_cast<std::size_t>(j - 1)] =
          impl.power_observers[static_cast<std::size_t>(j)];
    --impl.power_observer_count;
    return oSUCCESS;
  }
  return oINVALID_ARG;
}

// DESIGNDB.CFG (/MS/OPEN-R/MW/CONF/, Sony's SoundPlay sample): "[ERS-7]" sections of
// "KEYWORD PATH" lines; the file a keyword names is read into memory.
OStatus FindDesignData(const char* keyword, ODesignDataID* dataID, byte** data, size_t* size) {
  std::ifstream db(openr_host::map_object_path("/MS/OPEN-R/MW/CONF/DESIGNDB.CFG"));
  if (!db) return oNOT_FOUND;
  std::string line, section, path;
  while (std::getline(db, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string first, second;
    if (!(words >> first)) continue;
    if (first.front() == '[') {
      section = first;
      continue;
    }
    if (section == "[ERS-7]" && first == keyword && (words >> second)) path = second;
  }
  if (path.empty()) return oNOT_FOUND;
  std::ifstream file(openr_host::map_object_path(path.c_str()), std::ios::binary);
  if (!file) return oNOT_FOUND;
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (bytes.empty()) return oDESIGNDATA_SIZE_ZERO;
  openr_host::Impl& impl = runtime().impl();
  const MemoryRegionID id = impl.allocate(bytes.size());
  std::memcpy(impl.memory[id].get(), bytes.data(), bytes.size());
  *dataID = static_cast<ODesignDataID>(id);
  *data = impl.memory[id].get();
  *size = bytes.size();
  return oSUCCESS;
}

OStatus DeleteDesignData(ODesignDataID dataID) {
  openr_host::Impl& impl = runtime().impl();
  if (dataID >= impl.memory.size() || !impl.memory[dataID]) return oINVALID_ARG;
  impl.release(static_cast<MemoryRegionID>(dataID));
  return oSUCCESS;
}

OStatus GetRobotDesign(char* robotDesign) {
  std::strcpy(robotDesign, "ERS-7");
  return oSUCCESS;
}

OStatus GetMemoryStickStatus(OMemoryStickStatus* status) {
  *status = omemorystickWRITABLE;
  return oSUCCESS;
}

OStatus Fatal(OFatal fatal) {
  osyslog(osyslogERROR, "OPENR::Fatal(%lu)", static_cast<unsigned long>(fatal));
  runtime().impl().shutdown_requested = true;
  return oSUCCESS;
}

OStatus SetTime(const OTime&) { return oSUCCESS; }  // the host's clock is not set

OStatus GetTime(OTime* time) {
  *time = OTime(std::time(nullptr), 0);
  return oSUCCESS;
}

OStatus SetTimeDifference(sbyte) { return oSUCCESS; }
OStatus GetTimeDifference(sbyte* timeDifference) {
  *timeDifference = 0;
  return oSUCCESS;
}

OStatus SetVolumeSwitch(OVolumeSwitch volSW) {
  runtime().impl().volume_switch = volSW;
  return oSUCCESS;
}
OStatus GetVolumeSwitch(OVolumeSwitch* volSW) {
  *volSW = runtime().impl().volume_switch;
  return oSUCCESS;
}

// Level 1 middleware information: none on the host.
OStatus RequireMWInfo(MWIID) { return oNOT_FOUND; }
OStatus CancelMWInfo(MWIID) { return oNOT_FOUND; }
OStatus IsMWInfoRequired(MWIID, bool* required) {
  *required = false;
  return oSUCCESS;
}

// The SDK says not to use these; the system object makes its own vectors.
OStatus NewSensorFrameVectorData(size_t numSensors, MemoryRegionID* memID,
                                 OSensorFrameVectorData** baseAddr) {
  *baseAddr = new_frame_vector<OSensorFrameVectorData, OSensorFrameInfo, OSensorFrameData, OSensorValue>(
      numSensors, odataSENSOR_FRAME_VECTOR, memID);
  return oSUCCESS;
}

OStatus DeleteSensorFrameVectorData(MemoryRegionID memID) {
  runtime().impl().release(memID);
  return oSUCCESS;
}

OStatus NewFbkImageVectorData(MemoryRegionID* memID, OFbkImageVectorData** baseAddr) {
  std::size_t bytes = 0;
  *baseAddr = openr_host::new_image_vector(
      runtime().impl(),
      static_cast<OPrimitiveID>(openr_host::find_primitive("PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1")), memID,
      &bytes);
  return oSUCCESS;
}

OStatus DeleteFbkImageVectorData(MemoryRegionID memID) {
  runtime().impl().release(memID);
  return oSUCCESS;
}

}  // namespace OPENR
