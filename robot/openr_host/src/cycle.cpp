// The robot's cycle: what OVirtualRobotComm and OVirtualRobotAudioComm do on an ERS-7,
// one 8 ms frame at a time, four frames to a 32 ms sensor vector.
//
// Sources (Sony's OPEN-R SDK documentation):
// - Level2 Reference Guide 3.1: the Effector receives joint and LED commands and sends
//   a READY EVENT once the output of a received OCommandVectorData is completed; the
//   Sensor sends four frames (32 ms) in one OSensorFrameVectorData.
// - Level2 Reference Guide 4.2 (OCommandInfo): only numFrames of a command's
//   ocommandMAX_FRAMES (16) frames are processed; frameNumber receives the sequence
//   number of the frame its first frame plays in; ODataVectorInfo.wait delays a
//   vector's output by that many 8 ms frames.
// - ODataFormats.h: OLEDCommandValue2/3's and OJointCommandValue4's period is in frames
//   of 8 ms (Sony's BlinkingHeadLED sample: "8ms * 64 = 512ms" for period 64), so a
//   value holds for its period before the next one plays.
// - Level2 Reference Guide 3.2: the Speaker sends READY once a received
//   OSoundVectorData has been output. Model Information for ERS-7 3.1.2: 8 or 16 kHz,
//   8 or 16 bit linear PCM, mono; Sony's SoundPlay sample: 8-bit data is signed.
// - Model Information for ERS-7 3.2.5 (1): the head's near and far distance sensors
//   take turns, one a frame (frame 0 near, 1 far, ...); the one whose turn it is not
//   reads signal 0 with the value of its latest turn.
//
// Several connections on the effector each have a queue of their own; a primitive is
// driven each frame by the connection whose playing buffer commands it (the last in
// CONNECT.CFG's order when two do). Nothing here allocates.
#include <OPENR/ODataFormats.h>

#include <algorithm>
#include <cstring>

#include "internal.hpp"
#include "openr_host/recorders.hpp"

namespace openr_host {

bool Connection::accept(RCRegion* region) {
  if ((end != RobotEnd::kEffector && end != RobotEnd::kSpeaker) || queued == kEffectorQueue) return false;
  region->AddReference();
  queue[static_cast<std::size_t>(queued++)] = region;
  if (end == RobotEnd::kEffector) Runtime::current()->record(CallKind::kCommandBuffer);
  return true;
}

void Connection::pop() {
  if (queued == 0) return;
  queue[0]->RemoveReference();
  for (int i = 1; i < queued; ++i)
    queue[static_cast<std::size_t>(i - 1)] = queue[static_cast<std::size_t>(i)];
  queue[static_cast<std::size_t>(--queued)] = nullptr;
  frame = 0;
  wait_left = -1;
  sound_offset = 0;
}

namespace {

// Whether a command type's values each hold for a period of their own (ODataFormats.h).
bool has_period(ODataType type) {
  return type == odataLED_COMMAND2 || type == odataLED_COMMAND3 || type == odataJOINT_COMMAND4;
}

// How many 8 ms frames value f of a command with periods holds: its period, at least one.
int value_period(const OCommandInfo& info, const OCommandData& data, int f) {
  word period = 1;
  if (info.type == odataLED_COMMAND2)
    period = reinterpret_cast<const OLEDCommandValue2*>(data.value)[f].period;
  if (info.type == odataLED_COMMAND3)
    period = reinterpret_cast<const OLEDCommandValue3*>(data.value)[f].period;
  if (info.type == odataJOINT_COMMAND4)
    period = reinterpret_cast<const OJointCommandValue4*>(data.value)[f].period;
  return std::max<int>(period, 1);
}

int value_count(const OCommandInfo& info) {
  return static_cast<int>(std::min<std::size_t>(info.numFrames, ocommandMAX_FRAMES));
}

// How many 8 ms frames one command of a vector lasts: numFrames frames, each held for
// its period where the type has one.
int command_frames(const OCommandInfo& info, const OCommandData& data) {
  const int n = value_count(info);
  if (!has_period(info.type)) return n;
  int total = 0;
  for (int f = 0; f < n; ++f) total += value_period(info, data, f);
  return total;
}

// Which of a command's values plays at frame `at` of its vector; -1 past its end.
int value_at(const OCommandInfo& info, const OCommandData& data, int at) {
  const int n = value_count(info);
  if (!has_period(info.type)) return at < n ? at : -1;
  for (int f = 0; f < n; ++f) {
    at -= value_period(info, data, f);
    if (at < 0) return f;
  }
  return -1;
}

int vector_frames(OCommandVectorData& vector) {
  int frames = 0;
  for (std::size_t i = 0; i < vector.vectorInfo.numData; ++i) {
    const int c = static_cast<int>(i);
    frames = std::max(frames, command_frames(*vector.GetInfo(c), *vector.GetData(c)));
  }
  return std::max(frames, 1);  // an empty vector still takes its frame
}

// Plays frame `connection.frame` of the connection's current vector into `out`.
void play_commands(OCommandVectorData& vector, int at, EffectorFrame& out) {
  for (std::size_t i = 0; i < vector.vectorInfo.numData; ++i) {
    const int c = static_cast<int>(i);
    const OCommandInfo& info = *vector.GetInfo(c);
    const OCommandData& data = *vector.GetData(c);
    const PrimitiveInfo* primitive = primitive_info(info.primitiveID);
    if (primitive == nullptr) continue;
    const int f = value_at(info, data, at);
    if (f < 0) continue;
    const auto index = static_cast<std::size_t>(primitive->index);
    switch (primitive->kind) {
      case PrimitiveKind::kJoint:
        if (info.type == odataJOINT_COMMAND2 || info.type == odataJOINT_COMMAND) {
          // OJointCommandValue and OJointCommandValue2 both begin with the target.
          out.joint_urad[index] = data.value[f].value[0];
          out.joint_commanded[index] = true;
        }
        break;
      case PrimitiveKind::kEar:
        if (info.type == odataJOINT_COMMAND4)
          out.ear[index] =
              static_cast<int>(reinterpret_cast<const OJointCommandValue4*>(data.value)[f].value);
        break;
      case PrimitiveKind::kLed2:
      case PrimitiveKind::kLed3:
        if (info.type == odataLED_COMMAND2) {
          out.led[index] = reinterpret_cast<const OLEDCommandValue2*>(data.value)[f].led == oledON ? 255 : 0;
        } else if (info.type == odataLED_COMMAND3) {
          const OLEDCommandValue3& v = reinterpret_cast<const OLEDCommandValue3*>(data.value)[f];
          out.led[index] = std::clamp<int>(v.intensity, 0, 255);
          out.led_mode[index] = v.mode;
        }
        break;
      default: break;
    }
  }
}

// The system end asserts ready: the subject's Ready entry runs (connections.cpp).
void ready(Impl& impl, Connection& connection) {
  connection.observer_ready = true;
  deliver_ready(impl, connection, true);
}

// Hands one region to an observer's Notify entry; it holds a reference meanwhile.
void notify(Impl& impl, Connection& connection, RCRegion* region) {
  connection.observer_ready = false;  // one notification per AssertReady
  region->AddReference();
  deliver_notify(impl, connection, &region, 1);
  region->RemoveReference();
}

RCRegion* free_region(std::array<RCRegion*, Impl::kSensorRegions>& regions) {
  for (RCRegion* region : regions) {
    if (region->NumberOfReference() == 1) return region;
  }
  return nullptr;
}

// The head IR's turns: the near sensor reads on even frames, the far one on odd frames;
// the other reads signal 0 and keeps the value of its latest turn.
void head_ir_turns(Impl& impl, OSensorFrameVectorData& sensors, int sample, longword frame_number) {
  const int turn = static_cast<int>(frame_number % 2);  // 0 near, 1 far
  for (std::size_t i = 0; i < sensors.vectorInfo.numData; ++i) {
    const int c = static_cast<int>(i);
    const PrimitiveInfo* info = primitive_info(sensors.GetInfo(c)->primitiveID);
    if (info == nullptr || info->kind != PrimitiveKind::kSensor) continue;
    int which = -1;
    if (info->index == static_cast<int>(SensorChannel::kHeadNearIr)) which = 0;
    if (info->index == static_cast<int>(SensorChannel::kHeadFarIr)) which = 1;
    if (which < 0) continue;
    OSensorValue& value = sensors.GetData(c)->frame[sample];
    OSensorValue& held = impl.head_ir_held[static_cast<std::size_t>(which)];
    if (which == turn) {
      held = value;
    } else {
      value.value = held.value;
      value.signal = 0;
    }
  }
}

// Bytes one 8 ms frame of a sound takes, and the sample it starts with as 16 kHz 16-bit.
std::size_t sound_bytes_per_frame(const OSoundInfo& info) {
  const std::size_t rate = info.samplingRate != 0 ? info.samplingRate : 16000;
  const std::size_t bytes = info.bitsPerSample == 8 ? 1 : 2;
  const std::size_t channels = info.channel == osoundchannelSTEREO ? 2 : 1;
  return rate * bytes * channels * klopfdog::ers7::kFrameMs / 1000;
}

// The sensor vector this cycle fills (one no object holds), stamped with its first frame.
RCRegion* next_sensor_region(Impl& impl, longword first_frame) {
  RCRegion* sensors = free_region(impl.sensor_regions);
  if (sensors == nullptr) sensors = impl.sensor_regions[0];  // an object holds them all: reuse the oldest
  auto* vector = reinterpret_cast<OSensorFrameVectorData*>(sensors->Base());
  for (std::size_t i = 0; i < vector->vectorInfo.numData; ++i)
    vector->GetInfo(static_cast<int>(i))->frameNumber = first_frame;
  return sensors;
}

// Frame `number` of a connection's playing buffer (after its vectorInfo.wait) into `out`;
// true when that was the buffer's last frame and it has left the queue.
bool play_buffer_frame(Connection& connection, longword number, EffectorFrame& out) {
  auto* vector = reinterpret_cast<OCommandVectorData*>(connection.queue[0]->Base());
  if (connection.wait_left < 0) connection.wait_left = static_cast<int>(vector->vectorInfo.wait);
  if (connection.wait_left > 0) {
    --connection.wait_left;
    return false;
  }
  if (connection.frame == 0) {
    for (std::size_t i = 0; i < vector->vectorInfo.numData; ++i)
      vector->GetInfo(static_cast<int>(i))->frameNumber = number;
  }
  play_commands(*vector, connection.frame, out);
  connection.played = true;
  if (++connection.frame < vector_frames(*vector)) return false;
  connection.pop();
  return true;
}

// The effector's frame `number` into impl.effector_frame, from every connection's playing
// buffer; the buffers it finished join impl.completed. True when a connection that has
// played before had nothing to play (an underrun).
bool play_effector_frame(Impl& impl, longword number, int& completed_count) {
  impl.effector_frame.joint_commanded.fill(false);
  bool underrun = false;
  for (Connection* connection : impl.at(SystemService::kEffector)) {
    if (connection->queued == 0) {
      underrun |= connection->played;
      continue;
    }
    if (play_buffer_frame(*connection, number, impl.effector_frame) &&
        completed_count < static_cast<int>(impl.completed.size()))
      impl.completed[static_cast<std::size_t>(completed_count++)] = connection;
  }
  return underrun;
}

void ready_completed(Impl& impl, int completed_count) {
  for (int i = 0; i < completed_count; ++i) ready(impl, *impl.completed[static_cast<std::size_t>(i)]);
}

// The camera's image of the cycle's last frame, when an image observer is ready and no
// object still holds the last one; true when one was taken.
bool capture_image(Impl& impl, OVirtualRobotComm& robot, longword last_frame) {
  bool image_wanted = false;
  for (Connection* connection : impl.at(SystemService::kImage)) image_wanted |= connection->observer_ready;
  if (!image_wanted || impl.image_region->NumberOfReference() != 1) return false;
  auto* image = reinterpret_cast<OFbkImageVectorData*>(impl.image_region->Base());
  if (!robot.capture(*image, static_cast<std::uint16_t>(impl.field_counter + 1))) return false;
  ++impl.field_counter;
  write_tags(*image, impl.field_counter);
  for (std::size_t layer = 0; layer < image->vectorInfo.numData; ++layer)
    image->GetInfo(static_cast<int>(layer))->frameNumber = last_frame;
  return true;
}

// The sensor vector to every ready sensor observer; gives how many were not ready.
long notify_sensors(Impl& impl, RCRegion* sensors) {
  long withheld = 0;
  for (Connection* connection : impl.at(SystemService::kSensor)) {
    if (connection->observer_ready) {
      notify(impl, *connection, sensors);
    } else {
      ++withheld;
    }
  }
  return withheld;
}

// Idle effector connections that were never fed ask again every 32 ms while ready.
void ready_idle_effectors(Impl& impl) {
  for (Connection* connection : impl.at(SystemService::kEffector)) {
    if (connection->queued == 0 && !connection->played && connection->observer_ready)
      ready(impl, *connection);
  }
}

}  // namespace

void Runtime::play_speaker_frame() {
  Impl& impl = *impl_;
  auto& mix = impl.speaker_mix;
  std::fill(mix.begin(), mix.end(), 0);
  bool any = false;
  for (Connection* connection : impl.system[static_cast<int>(SystemService::kSpeaker)]) {
    if (connection->queued == 0) continue;
    auto* vector = reinterpret_cast<OSoundVectorData*>(connection->queue[0]->Base());
    if (vector->vectorInfo.numData == 0) {
      connection->pop();
      ready(impl, *connection);
      continue;
    }
    const OSoundInfo& info = *vector->GetInfo(0);
    const byte* data = vector->GetData(0);
    const std::size_t per_frame = sound_bytes_per_frame(info);
    const bool eight = info.bitsPerSample == 8;
    const bool stereo = info.channel == osoundchannelSTEREO;
    const std::size_t bytes_per_sample = (eight ? 1 : 2) * (stereo ? 2 : 1);
    const std::size_t rate = info.samplingRate != 0 ? info.samplingRate : 16000;
    const std::size_t end = std::min(info.dataSize, connection->sound_offset + per_frame);
    for (std::size_t out = 0; out < mix.size(); ++out) {
      // 16 kHz output: an 8 kHz sound's samples play twice.
      const std::size_t sample = out * rate / 16000;
      const std::size_t at = connection->sound_offset + sample * bytes_per_sample;
      if (at + bytes_per_sample > end) break;
      int value = eight ? static_cast<int>(static_cast<signed char>(data[at])) * 256
                        : static_cast<int>(static_cast<std::int16_t>(data[at] | data[at + 1] << 8));
      mix[out] = std::clamp(mix[out] + value, -32768, 32767);
    }
    any = true;
    connection->sound_offset += per_frame;
    if (connection->sound_offset >= info.dataSize) {
      connection->pop();
      ready(impl, *connection);
    }
  }
  if (speaker_wav_ != nullptr && (any || speaker_wav_->started()))
    speaker_wav_->write_frame(mix.data(), mix.size());
}

void Runtime::cycle() {
  Impl& impl = *impl_;
  poll_network(0);
  dispatch_messages(impl);
  const longword first_frame = static_cast<longword>(impl.frame_number + 1);
  RCRegion* sensors = next_sensor_region(impl, first_frame);
  auto* sensor_vector = reinterpret_cast<OSensorFrameVectorData*>(sensors->Base());
  int completed_count = 0;  // buffers in impl.completed: those that ended with this cycle's last frame
  bool underrun = false;
  for (int k = 0; k < klopfdog::ers7::kFramesPerUpdate; ++k) {
    const longword number = first_frame + static_cast<longword>(k);
    underrun |= play_effector_frame(impl, number, completed_count);
    robot_->play_frame(impl.effector_frame, power_, *sensor_vector, k);
    head_ir_turns(impl, *sensor_vector, k, number);
    impl.latest_sensors = sensor_vector;
    impl.latest_sample = k;
    impl.frame_number = static_cast<std::int64_t>(number);
    play_speaker_frame();
    if (joint_log_ != nullptr) record_joints(*sensor_vector, k);
    // The buffers this frame finished: Ready now, once the frame is out; those that end
    // with the cycle's last frame wait for the sensor vector (below).
    if (k + 1 < klopfdog::ers7::kFramesPerUpdate) {
      ready_completed(impl, completed_count);
      completed_count = 0;
    }
  }
  if (underrun) ++effector_underruns_;
  // The camera's image of this instant is rendered before any object hears of the 32 ms:
  // on the robot the camera is hardware beside the CPU, and here its render (about 1 ms)
  // would otherwise hold up what an object does next, e.g. the PC's answer to the sensor
  // frame the object has just sent (the round trip's tail, docs/protocol.md).
  const bool captured = capture_image(impl, *robot_, first_frame + klopfdog::ers7::kFramesPerUpdate - 1);
  sensor_withheld_ += notify_sensors(impl, sensors);
  for (Connection* connection : impl.at(SystemService::kImage)) {
    if (captured && connection->observer_ready) notify(impl, *connection, impl.image_region);
  }
  deliver_mic(first_frame);
  // The buffers that ended with the last frame: their Ready comes after the sensor
  // vector of the same 32 ms, so an object answers them knowing the latest frame.
  ready_completed(impl, completed_count);
  if (cycle_ > 0) ready_idle_effectors(impl);
  watch_power();
  dispatch_messages(impl);
  ++cycle_;
}

// The microphones: 32 ms of 16 kHz 16-bit stereo every cycle (Level2 Reference Guide 3.2,
// Model Information for ERS-7 3.2.2). The simulated dog hears nothing: silence.
void Runtime::deliver_mic(longword frame_number) {
  Impl& impl = *impl_;
  auto& mics = impl.system[static_cast<int>(SystemService::kMic)];
  if (mics.empty()) return;
  if (impl.mic.region == nullptr) {
    constexpr std::size_t kBytes = 16000 * 2 * 2 * klopfdog::ers7::kSensorUpdateMs / 1000;
    const std::size_t info_bytes = sizeof(ODataVectorInfo) + sizeof(OSoundInfo);
    const MemoryRegionID id = impl.allocate(info_bytes + kBytes);
    auto* vector = reinterpret_cast<OSoundVectorData*>(impl.memory[id].get());
    std::memset(vector, 0, info_bytes + kBytes);
    vector->vectorInfo.memRegionID = id;
    vector->vectorInfo.totalSize = info_bytes + kBytes;
    vector->vectorInfo.type = odataSOUND_VECTOR;
    vector->vectorInfo.infoOffset = sizeof(ODataVectorInfo);
    vector->vectorInfo.infoSize = sizeof(OSoundInfo);
    vector->vectorInfo.maxNumData = 1;
    vector->vectorInfo.numData = 1;
    OSoundInfo* info = vector->GetInfo(0);
    info->type = odataSOUND;
    info->primitiveID = static_cast<OPrimitiveID>(find_primitive("PRM:/r1/c1/c2/c3/m1-Mic:M1"));
    info->frameSize = 2 * 2;
    info->dataOffset = info_bytes;
    info->maxDataSize = kBytes;
    info->dataSize = kBytes;
    info->actualDataSize = kBytes;
    info->format = osoundformatPCM;
    info->channel = osoundchannelSTEREO;
    info->samplingRate = 16000;
    info->bitsPerSample = 16;
    impl.mic.region = new RCRegion(id, 0, vector, info_bytes + kBytes);
  }
  if (impl.mic.region->NumberOfReference() != 1) return;  // an object still holds the last one
  reinterpret_cast<OSoundVectorData*>(impl.mic.region->Base())->GetInfo(0)->frameNumber = frame_number;
  for (Connection* connection : mics) {
    if (connection->observer_ready) notify(impl, *connection, impl.mic.region);
  }
}

void Runtime::record_joints(OSensorFrameVectorData& sensors, int sample) {
  Impl& impl = *impl_;
  auto& angles = impl.log_angles;
  for (std::size_t i = 0; i < sensors.vectorInfo.numData; ++i) {
    const int c = static_cast<int>(i);
    const PrimitiveInfo* info = primitive_info(sensors.GetInfo(c)->primitiveID);
    if (info == nullptr || info->kind != PrimitiveKind::kJoint) continue;
    const auto* joint = reinterpret_cast<const OJointValue*>(sensors.GetData(c)->frame);
    angles[static_cast<std::size_t>(info->index)] = joint[sample].value / 1e6;
  }
  for (int ear = 0; ear < kEarCount; ++ear) {
    angles[static_cast<std::size_t>(klopfdog::ers7::kJointCount + ear)] =
        impl.effector_frame.ear[static_cast<std::size_t>(ear)] == static_cast<int>(ojoint4_STATE1) ? kEarUpRad
                                                                                                   : 0.0;
  }
  joint_log_->write_frame(static_cast<double>(impl.frame_number) * klopfdog::ers7::kFrameMs / 1000.0,
                          angles.data(), angles.size());
}

}  // namespace openr_host
