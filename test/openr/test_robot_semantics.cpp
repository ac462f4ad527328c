// The robot's semantics on the host, each as Sony's OPEN-R documentation gives it (the
// sources are in robot/openr_host/src/cycle.cpp, openr_api.cpp and camera.cpp): command
// buffers play numFrames frames of 8 ms, an effector's Ready when a buffer is done,
// several subjects on the effector, LEDs and ears, gains and limp joints, GetJointValue,
// the power observer, Shutdown, the camera's layers and tag row, the head IR's turns,
// and the joint log.
#include <Probe.h>
#include <ProbeStub.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <OPENR/OPENRAPI.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "klopfdog/sim/dog_world.hpp"
#include "klopfdog/sim/sim_robot_comm.hpp"
#include "klopfdog/sim/views.hpp"
#include "openr_host/recorders.hpp"
#include "openr_host/runtime.hpp"

namespace {

using namespace klopfdog;
using openr_host::EffectorFrame;
using openr_host::PowerState;

constexpr const char* kConnect =
    "Probe.Move.OCommandVectorData.S OVirtualRobotComm.Effector.OCommandVectorData.O\n"
    "Probe.Lights.OCommandVectorData.S OVirtualRobotComm.Effector.OCommandVectorData.O\n"
    "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S Probe.Sensor.OSensorFrameVectorData.O\n"
    "OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S Probe.Image.OFbkImageVectorData.O\n"
    "Probe.Speaker.OSoundVectorData.S OVirtualRobotAudioComm.Speaker.OSoundVectorData.O\n"
    "OVirtualRobotAudioComm.Mic.OSoundVectorData.S Probe.Mic.OSoundVectorData.O\n";

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("klopfdog_semantics_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string write_connect_cfg() {
  const std::string path = temp_path("CONNECT.CFG");
  std::ofstream(path) << kConnect;
  return path;
}

// A robot without physics: records every frame it is told to play; sample n (the n-th
// frame played) reads joint j as 1000 * n + j micro-radians, the head IR near as
// 100000 + n and far as 200000 + n micrometres.
struct FakeRobot : openr_host::OVirtualRobotComm {
  FakeRobot() { frames.reserve(4096); }
  void play_frame(const EffectorFrame& frame, const PowerState& power, OSensorFrameVectorData& sensors,
                  int sample) override {
    frames.push_back(frame);
    last_power = power;
    write_sample(sensors, sample);
  }
  void write_sample(OSensorFrameVectorData& sensors, int sample) const override {
    const auto n = static_cast<slongword>(frames.size());
    for (std::size_t i = 0; i < sensors.vectorInfo.numData; ++i) {
      const int c = static_cast<int>(i);
      const openr_host::PrimitiveInfo* info = openr_host::primitive_info(sensors.GetInfo(c)->primitiveID);
      OSensorValue& v = sensors.GetData(c)->frame[sample];
      v.signal = 1;
      if (info->kind == openr_host::PrimitiveKind::kJoint) v.value = 1000 * n + info->index;
      if (info->index == static_cast<int>(openr_host::SensorChannel::kHeadNearIr)) v.value = 100000 + n;
      if (info->index == static_cast<int>(openr_host::SensorChannel::kHeadFarIr)) v.value = 200000 + n;
      if (info->kind == openr_host::PrimitiveKind::kSensor &&
          info->index != static_cast<int>(openr_host::SensorChannel::kHeadNearIr) &&
          info->index != static_cast<int>(openr_host::SensorChannel::kHeadFarIr))
        v.value = 0;
    }
  }
  bool capture(OFbkImageVectorData& image, std::uint16_t) override {
    for (std::size_t l = 0; l < image.vectorInfo.numData; ++l) {
      OFbkImageInfo* info = image.GetInfo(static_cast<int>(l));
      std::memset(image.GetData(static_cast<int>(l)), 7, info->dataSize);  // the runtime writes the tag row
    }
    return true;
  }
  std::vector<EffectorFrame> frames;
  PowerState last_power;
};

openr_host::RuntimeConfig config(const std::string& connect) {
  openr_host::RuntimeConfig c;
  c.connect_cfg = connect;
  c.print_log = false;
  return c;
}

openr_host::Runtime* g_runtime = nullptr;
long frames_now() { return g_runtime != nullptr ? static_cast<long>(g_runtime->frames()) : -1; }

template <typename Robot>
struct Rig {
  explicit Rig(Robot& robot, bool observe_power = false, OPowerStatus watch = OPowerStatus())
      : connect(write_connect_cfg()), runtime(config(connect), robot) {
    g_runtime = &runtime;
    runtime.add_object(Probe_object_type());
    runtime.init();
    probe = dynamic_cast<Probe*>(runtime.object("Probe"));
    probe->frames_now = frames_now;
    probe->observe_power = observe_power;
    probe->power_watch = watch;
    runtime.start();
  }
  ~Rig() {
    g_runtime = nullptr;
    std::remove(connect.c_str());
  }
  std::string connect;
  openr_host::Runtime runtime;
  Probe* probe = nullptr;
};

OPrimitiveID open(const char* locator) {
  OPrimitiveID id = oprimitiveID_UNDEF;
  EXPECT_EQ(OPENR::OpenPrimitive(locator, &id), oSUCCESS) << locator;
  return id;
}

constexpr const char* kNeckPan = "PRM:/r1/c1/c2-Joint2:12";

// A buffer of `frames` frames for the neck pan: frame f targets base + f micro-radians.
void fill_joint(OCommandVectorData* v, OPrimitiveID id, int frames, slongword base) {
  v->SetNumData(1);
  v->GetInfo(0)->Set(odataJOINT_COMMAND2, id, static_cast<size_t>(frames));
  auto* values = reinterpret_cast<OJointCommandValue2*>(v->GetData(0)->value);
  for (int f = 0; f < frames; ++f) values[f].value = base + f;
}

TEST(OpenrSemantics, ASixteenFrameBufferPlaysFrameByFrameFor128Ms) {
  FakeRobot robot;
  Rig<FakeRobot> rig(robot);
  const OPrimitiveID pan = open(kNeckPan);
  fill_joint(rig.probe->move_vector(0), pan, 16, 500000);
  rig.probe->send_move(0, 1);
  for (int c = 0; c < 6; ++c) rig.runtime.cycle();
  ASSERT_EQ(robot.frames.size(), 24u);
  const std::size_t joint = ers7::kNeckPan;
  for (std::size_t f = 0; f < 16; ++f) {
    EXPECT_TRUE(robot.frames[f].joint_commanded[joint]) << "frame " << f;
    EXPECT_EQ(robot.frames[f].joint_urad[joint], 500000 + static_cast<slongword>(f)) << "frame " << f;
  }
  for (std::size_t f = 16; f < 24; ++f) {
    EXPECT_FALSE(robot.frames[f].joint_commanded[joint]) << "frame " << f << ": the buffer is done";
    EXPECT_EQ(robot.frames[f].joint_urad[joint], 500015) << "the last target holds";
  }
  // Its Ready came once its 16th frame (128 ms) had played, and its first frame's number is recorded.
  ASSERT_GE(rig.probe->move_readies, 1);
  bool ready_at_16 = false;
  for (int i = 0; i < rig.probe->move_readies && i < Probe::kMaxReadies; ++i)
    ready_at_16 |= rig.probe->move_ready_frame[i] == 16;
  EXPECT_TRUE(ready_at_16);
  EXPECT_EQ(rig.probe->move_vector(0)->GetInfo(0)->frameNumber, 1u);
  EXPECT_EQ(rig.runtime.frames(), 24);
}

TEST(OpenrSemantics, TwoBuffersQueueAndEachEndsWithItsOwnReady) {
  FakeRobot robot;
  Rig<FakeRobot> rig(robot);
  const OPrimitiveID pan = open(kNeckPan);
  fill_joint(rig.probe->move_vector(0), pan, 6, 100);  // 48 ms
  fill_joint(rig.probe->move_vector(1), pan, 3, 900);  // 24 ms
  rig.probe->send_move(0, 2);                          // one notification with both, as MovingLegs7 primes
  const int readies_before = rig.probe->move_readies;
  for (int c = 0; c < 3; ++c) rig.runtime.cycle();
  const std::size_t joint = ers7::kNeckPan;
  EXPECT_EQ(robot.frames[5].joint_urad[joint], 105);
  EXPECT_EQ(robot.frames[6].joint_urad[joint], 900) << "the second buffer follows without a gap";
  EXPECT_EQ(robot.frames[8].joint_urad[joint], 902);
  EXPECT_FALSE(robot.frames[9].joint_commanded[joint]);
  std::vector<long> at;
  for (int i = readies_before; i < rig.probe->move_readies; ++i) at.push_back(rig.probe->move_ready_frame[i]);
  EXPECT_EQ(at, (std::vector<long>{6, 9}));
  EXPECT_EQ(rig.probe->move_vector(1)->GetInfo(0)->frameNumber, 7u);
}

TEST(OpenrSemantics, TwoSubjectsOnTheEffectorEachDriveTheirOwnPrimitives) {
  FakeRobot robot;
  Rig<FakeRobot> rig(robot);
  const OPrimitiveID pan = open(kNeckPan);
  const OPrimitiveID ear = open("PRM:/r1/c1/c2/c3/e5-Joint4:15");
  const OPrimitiveID face = open("PRM:/r1/c1/c2/c3/la-LED3:la");
  const OPrimitiveID mode = open("PRM:/r1/c1/c2/c3/l3-LED2:l3");
  fill_joint(rig.probe->move_vector(0), pan, 8, 42);
  rig.probe->send_move(0, 1);
  OCommandVectorData* lights = rig.probe->lights_vector(0);
  lights->SetNumData(2);
  lights->GetInfo(0)->Set(odataLED_COMMAND3, face, 2);
  auto* l3 = reinterpret_cast<OLEDCommandValue3*>(lights->GetData(0)->value);
  l3[0].intensity = 200;
  l3[0].mode = oled3_MODE_B;
  l3[0].period = 2;  // 16 ms
  l3[1].intensity = 10;
  l3[1].mode = oled3_MODE_B;
  l3[1].period = 1;
  lights->GetInfo(1)->Set(odataJOINT_COMMAND4, ear, 1);
  auto* e4 = reinterpret_cast<OJointCommandValue4*>(lights->GetData(1)->value);
  e4[0].value = ojoint4_STATE1;
  e4[0].period = 4;
  rig.probe->send_lights(0);
  OCommandVectorData* more = rig.probe->lights_vector(1);
  more->SetNumData(1);
  more->GetInfo(0)->Set(odataLED_COMMAND2, mode, 1);
  auto* l2 = reinterpret_cast<OLEDCommandValue2*>(more->GetData(0)->value);
  l2[0].led = oledON;
  l2[0].period = 1;
  for (int c = 0; c < 3; ++c) rig.runtime.cycle();
  const int face_led = openr_host::primitive_info(face)->index;
  const int mode_led = openr_host::primitive_info(mode)->index;
  ASSERT_GE(robot.frames.size(), 8u);
  for (std::size_t f = 0; f < 8; ++f)
    EXPECT_EQ(robot.frames[f].joint_urad[ers7::kNeckPan], 42 + static_cast<int>(f));
  EXPECT_EQ(robot.frames[0].led[static_cast<std::size_t>(face_led)], 200);
  EXPECT_EQ(robot.frames[1].led[static_cast<std::size_t>(face_led)], 200) << "period 2: held for 16 ms";
  EXPECT_EQ(robot.frames[2].led[static_cast<std::size_t>(face_led)], 10);
  EXPECT_EQ(robot.frames[2].led_mode[static_cast<std::size_t>(face_led)], oled3_MODE_B);
  EXPECT_EQ(robot.frames[0].ear[0], static_cast<int>(ojoint4_STATE1));
  EXPECT_EQ(robot.frames[0].ear[1], static_cast<int>(ojoint4_STATE0));
  EXPECT_EQ(rig.probe->lights_readies >= 1, true)
      << "the lights' buffer (4 frames with the ear's period) ended";
  rig.probe->send_lights(1);
  rig.runtime.cycle();
  EXPECT_EQ(robot.frames.back().led[static_cast<std::size_t>(mode_led)], 255);
  EXPECT_EQ(robot.frames.back().led[static_cast<std::size_t>(face_led)], 10) << "an LED holds its last value";
}

TEST(OpenrSemantics, GainsFollowTheReferenceGuide) {
  FakeRobot robot;
  Rig<FakeRobot> rig(robot);
  const OPrimitiveID pan = open(kNeckPan);
  word p = 1, i = 1, d = 1, ps = 1, is = 1, ds = 1;
  EXPECT_EQ(OPENR::GetJointGain(pan, &p, &i, &d, &ps, &is, &ds), oGAIN_DISABLED);
  EXPECT_EQ(p, 0);
  EXPECT_EQ(OPENR::SetJointGain(pan, 8, 2, 4, 14, 2, 15), oGAIN_DISABLED)
      << "nothing is set on a disabled gain";
  EXPECT_EQ(OPENR::EnableJointGain(pan), oSUCCESS);
  EXPECT_FALSE(rig.runtime.power().joint_driven(ers7::kNeckPan)) << "enabled, but no gain values yet";
  EXPECT_EQ(OPENR::SetDefaultJointGain(pan), oSUCCESS);
  EXPECT_EQ(OPENR::GetJointGain(pan, &p, &i, &d, &ps, &is, &ds), oSUCCESS);
  // Model Information for ERS-7 2.2, the neck pan's standard gains.
  EXPECT_EQ(p, 0x08);
  EXPECT_EQ(i, 0x02);
  EXPECT_EQ(d, 0x04);
  EXPECT_EQ(ps, 0x0E);
  EXPECT_EQ(is, 0x02);
  EXPECT_EQ(ds, 0x0F);
  OPENR::SetMotorPower(opowerON);
  EXPECT_TRUE(rig.runtime.power().joint_driven(ers7::kNeckPan));
  EXPECT_EQ(OPENR::DisableJointGain(pan), oSUCCESS);
  EXPECT_TRUE(rig.runtime.power().joint_limp(ers7::kNeckPan));
  EXPECT_EQ(OPENR::GetJointGain(pan, &p, &i, &d, &ps, &is, &ds), oGAIN_DISABLED);
  EXPECT_EQ(OPENR::EnableJointGain(pan), oSUCCESS);
  EXPECT_TRUE(rig.runtime.power().joint_limp(ers7::kNeckPan)) << "a disabled gain was set to 0";
  EXPECT_EQ(OPENR::SetJointGain(oprimitiveID_UNDEF, 0x0A, 4, 2, 14, 2, 15), oSUCCESS) << "every opened joint";
  EXPECT_TRUE(rig.runtime.power().joint_driven(ers7::kNeckPan));
  EXPECT_FALSE(rig.runtime.power().gain[ers7::kNeckTilt].touched) << "only opened joints";
  OPrimitiveID camera = open("PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1");
  EXPECT_EQ(OPENR::EnableJointGain(camera), oINVALID_PRIMITIVE_ID);
}

TEST(OpenrSemantics, GetJointValueAndGetSensorValueReadTheLatestFrame) {
  FakeRobot robot;
  Rig<FakeRobot> rig(robot);
  const OPrimitiveID pan = open(kNeckPan);
  OJointValue value;
  ASSERT_EQ(OPENR::GetJointValue(pan, &value), oSUCCESS) << "before any frame: the robot as it stands";
  EXPECT_EQ(value.value, ers7::kNeckPan);
  rig.runtime.cycle();
  ASSERT_EQ(OPENR::GetJointValue(pan, &value), oSUCCESS);
  EXPECT_EQ(value.value, 4000 + ers7::kNeckPan) << "the 4th frame's sample";
  OSensorValue ir;
  ASSERT_EQ(OPENR::GetSensorValue(open("PRM:/r1/c1/c2/c3/p1-Sensor:p1"), &ir), oSUCCESS);
  EXPECT_EQ(ir.value, 100004) << "frame 4 is the near sensor's turn";
  EXPECT_EQ(OPENR::GetJointValue(open("PRM:/a1-Sensor:a1"), &value), oINVALID_PRIMITIVE_ID);
  EXPECT_EQ(OPENR::GetSensorValue(pan, &ir), oINVALID_PRIMITIVE_ID);
}

TEST(OpenrSemantics, TheHeadIrSensorsTakeTurns) {
  FakeRobot robot;
  Rig<FakeRobot> rig(robot);
  for (int c = 0; c < 2; ++c) rig.runtime.cycle();
  // The second vector: frames 5..8. Model Information for ERS-7 3.2.5: frame 0 is the
  // near sensor's turn, 1 the far one's; the other reads signal 0 and its latest value.
  ASSERT_EQ(rig.probe->sensor_notifies, 2);
  ASSERT_EQ(rig.probe->ir_frame_number, 5u);
  for (int k = 0; k < 4; ++k) {
    const int frame = 5 + k;
    const bool near_turn = frame % 2 == 0;
    SCOPED_TRACE("frame " + std::to_string(frame));
    EXPECT_EQ(rig.probe->ir_value[0][k], 100000 + (near_turn ? frame : frame - 1));
    EXPECT_EQ(rig.probe->ir_signal[0][k] != 0, near_turn);
    EXPECT_EQ(rig.probe->ir_value[1][k], 200000 + (near_turn ? frame - 1 : frame));
    EXPECT_EQ(rig.probe->ir_signal[1][k] != 0, !near_turn);
  }
  OSensorValue n, f;
  ASSERT_EQ(OPENR::GetSensorValue(open("PRM:/r1/c1/c2/c3/p1-Sensor:p1"), &n), oSUCCESS);
  ASSERT_EQ(OPENR::GetSensorValue(open("PRM:/r1/c1/c2/c3/p2-Sensor:p2"), &f), oSUCCESS);
  EXPECT_EQ(n.value, 100008);
  EXPECT_EQ(f.value, 200007);
  EXPECT_EQ(f.signal, 0);
}

TEST(OpenrSemantics, CameraLayersCarryTheirTagRow) {
  FakeRobot robot;
  Rig<FakeRobot> rig(robot);
  for (int c = 0; c < 3; ++c) rig.runtime.cycle();
  ASSERT_GE(rig.probe->images, 2);
  ASSERT_EQ(rig.probe->layers, 4);
  const Probe::Layer& h = rig.probe->layer[ofbkimageLAYER_H];
  EXPECT_EQ(h.type, odataFBK_YCrCb_HPF);
  EXPECT_EQ(h.width, 208);
  EXPECT_EQ(h.height, 160);
  EXPECT_EQ(h.skip, 5 * 208) << "six bands a row: Y, Cr, Cb, Y_LH, Y_HL, Y_HH";
  EXPECT_TRUE(h.hpf_band_valid);
  EXPECT_EQ(h.first_pixel, 7);
  EXPECT_EQ(h.last_pixel_row, 7) << "the row before the tag is pixels";
  EXPECT_EQ(h.tag_byte2, 0) << "the tag row is not";
  EXPECT_EQ(h.field_counter, rig.probe->images);
  const Probe::Layer& m = rig.probe->layer[ofbkimageLAYER_M];
  EXPECT_EQ(m.type, odataFBK_YCrCb);
  EXPECT_EQ(m.width, 104);
  EXPECT_EQ(m.height, 80);
  EXPECT_EQ(m.skip, 2 * 104);
  EXPECT_FALSE(m.hpf_band_valid) << "layer M has no high-pass bands";
  EXPECT_EQ(m.field_counter, rig.probe->images);
  EXPECT_EQ(rig.probe->layer[ofbkimageLAYER_L].width, 52);
  EXPECT_EQ(rig.probe->layer[ofbkimageLAYER_L].height, 40);
  const Probe::Layer& c = rig.probe->layer[ofbkimageLAYER_C];
  EXPECT_EQ(c.type, odataFBK_CDT);
  EXPECT_TRUE(c.valid);
  EXPECT_EQ(c.skip, 0);
}

TEST(OpenrSemantics, PowerObserverIsCalledOnThePauseButtonsEdgesAndShutdownEndsTheRun) {
  FakeRobot robot;
  OPowerStatus watch;
  watch.Set(orsbPAUSE, 0, opsoREMAINING_CAPACITY_NOT_NOTIFY, 3331, opsoTIME_DIF_NOT_NOTIFY,
            opsoVOLUME_NOT_NOTIFY);
  Rig<FakeRobot> rig(robot, true, watch);
  rig.runtime.cycle();
  EXPECT_EQ(rig.probe->power_notifies, 0);
  rig.runtime.press_pause_button();
  rig.runtime.cycle();
  ASSERT_EQ(rig.probe->power_notifies, 1);
  EXPECT_NE(rig.probe->power[0].robotStatus & orsbPAUSE, 0u);
  rig.runtime.cycle();
  EXPECT_EQ(rig.probe->power_notifies, 1) << "nothing changed";
  rig.runtime.press_pause_button();
  rig.runtime.cycle();
  ASSERT_EQ(rig.probe->power_notifies, 2) << "the falling edge too";
  EXPECT_EQ(rig.probe->power[1].robotStatus & orsbPAUSE, 0u);
  // 333.1 K = 59.95 C: notified when the temperature becomes that value, not when it leaves it.
  rig.runtime.set_temperature_c(59.95);
  rig.runtime.cycle();
  ASSERT_EQ(rig.probe->power_notifies, 3);
  EXPECT_EQ(rig.probe->power[2].temperature, 3331);
  rig.runtime.set_temperature_c(61.0);
  rig.runtime.cycle();
  EXPECT_EQ(rig.probe->power_notifies, 3);
  OPowerStatus now;
  ASSERT_EQ(OPENR::GetPowerStatus(&now), oSUCCESS);
  EXPECT_EQ(now.temperature, 3342) << "0.1 K";
  EXPECT_FALSE(rig.runtime.shutdown_requested());
  EXPECT_EQ(OPENR::Shutdown(OBootCondition(obcbPAUSE_SW)), oSUCCESS);
  EXPECT_TRUE(rig.runtime.shutdown_requested());
}

TEST(OpenrSemantics, JointLogHasALocatorColumnPerJointAndARowPerFrame) {
  FakeRobot robot;
  const std::string path = temp_path("joints.csv");
  {
    Rig<FakeRobot> rig(robot);
    openr_host::JointLog log(path);
    rig.runtime.set_joint_log(&log);
    rig.runtime.cycle();
    rig.runtime.cycle();
    EXPECT_FALSE(std::filesystem::exists(path)) << "written atomically: nothing until it is complete";
    rig.runtime.set_joint_log(nullptr);
    log.close();
  }
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> columns;
  std::stringstream fields(header);
  for (std::string f; std::getline(fields, f, ',');) columns.push_back(f);
  ASSERT_EQ(columns.size(), 21u);
  EXPECT_EQ(columns[0], "time_s");
  EXPECT_EQ(columns[1], "PRM:/r2/c1-Joint2:21");
  EXPECT_EQ(columns[18], "PRM:/r1/c1/c2/c3/c4-Joint2:14");
  EXPECT_EQ(columns[19], "PRM:/r1/c1/c2/c3/e5-Joint4:15");
  EXPECT_EQ(columns[20], "PRM:/r1/c1/c2/c3/e6-Joint4:16");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 8u) << "one row per 8 ms frame";
  EXPECT_EQ(rows[0].substr(0, 6), "0.008,");
  EXPECT_EQ(rows[7].substr(0, 6), "0.064,");
  // Frame 1's neck pan: 1000 * 1 + kNeckPan micro-radians.
  std::stringstream first(rows[0]);
  std::vector<double> values;
  for (std::string f; std::getline(first, f, ',');) values.push_back(std::stod(f));
  ASSERT_EQ(values.size(), 21u);
  EXPECT_NEAR(values[1 + ers7::kNeckPan], (1000 + ers7::kNeckPan) / 1e6, 1e-9);
  std::remove(path.c_str());
}

// The speaker plays what it is sent at its rate; --speaker-wav's file holds it as 16 kHz 16-bit.
TEST(OpenrSemantics, TheSpeakerPlaysEachBufferAtItsRateIntoTheWav) {
  FakeRobot robot;
  const std::string path = temp_path("speaker.wav");
  std::vector<std::int16_t> played;
  {
    Rig<FakeRobot> rig(robot);
    openr_host::SpeakerWav wav(path);
    rig.runtime.set_speaker_wav(&wav);
    // 16 kHz 16-bit: 1024 bytes are 512 samples, 32 ms (Sony's SoundPlay sample's unit).
    OSoundVectorData* a = rig.probe->sound_vector(0);
    a->GetInfo(0)->dataSize = Probe::kSoundBytes;
    a->GetInfo(0)->samplingRate = 16000;
    a->GetInfo(0)->bitsPerSample = 16;
    for (int i = 0; i < 512; ++i) {
      const auto v = static_cast<std::uint16_t>(static_cast<std::int16_t>(i * 50 - 12800));
      a->GetData(0)[2 * i] = static_cast<byte>(v & 0xff);
      a->GetData(0)[2 * i + 1] = static_cast<byte>(v >> 8);
    }
    // 8 kHz 8-bit signed: 256 bytes, 32 ms too.
    OSoundVectorData* b = rig.probe->sound_vector(1);
    b->GetInfo(0)->dataSize = 256;
    b->GetInfo(0)->samplingRate = 8000;
    b->GetInfo(0)->bitsPerSample = 8;
    for (int i = 0; i < 256; ++i) b->GetData(0)[i] = static_cast<byte>(static_cast<signed char>(i - 128));
    rig.probe->send_sound(0);
    rig.runtime.cycle();
    EXPECT_EQ(rig.probe->speaker_readies, 1);
    EXPECT_EQ(rig.probe->speaker_ready_frame, 4) << "ready once its 32 ms are out";
    rig.probe->send_sound(1);
    rig.runtime.cycle();
    EXPECT_EQ(rig.probe->speaker_readies, 2);
    EXPECT_EQ(rig.probe->speaker_ready_frame, 8);
    rig.runtime.cycle();  // silence
    EXPECT_GE(rig.probe->mic_notifies, 3) << "the microphones send every 32 ms";
    EXPECT_EQ(rig.probe->mic_bytes, 2048u) << "32 ms of 16 kHz 16-bit stereo";
    EXPECT_EQ(rig.probe->mic_rate, 16000);
    EXPECT_EQ(rig.probe->mic_channels, osoundchannelSTEREO);
    rig.runtime.set_speaker_wav(nullptr);
    wav.close();
  }
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 44u + 3 * 512 * 2) << "three cycles of 16 kHz 16-bit from the first sound on";
  EXPECT_EQ(bytes.substr(0, 4), "RIFF");
  EXPECT_EQ(bytes.substr(8, 8), "WAVEfmt ");
  auto sample = [&](std::size_t i) {
    return static_cast<std::int16_t>(static_cast<unsigned char>(bytes[44 + 2 * i]) |
                                     static_cast<unsigned char>(bytes[45 + 2 * i]) << 8);
  };
  EXPECT_EQ(sample(0), -12800);
  EXPECT_EQ(sample(511), 511 * 50 - 12800);
  EXPECT_EQ(sample(512), -128 * 256) << "8-bit samples scaled to 16 bits";
  EXPECT_EQ(sample(513), -128 * 256) << "an 8 kHz sample plays twice at 16 kHz";
  EXPECT_EQ(sample(514), -127 * 256);
  EXPECT_EQ(sample(1023), 127 * 256);
  EXPECT_EQ(sample(1024), 0) << "silence once nothing plays";
  std::remove(path.c_str());
}

// The simulated dog: a joint whose gain is disabled goes limp; an enabled one holds.
TEST(OpenrSemantics, ADisabledGainLetsTheSimulatedJointGoLimp) {
  auto run = [](bool disable) {
    sim::DogWorld world(sim::DogWorldConfig{});
    sim::SimRobotComm port(world, {false});
    Rig<sim::SimRobotComm> rig(port);
    const OPrimitiveID tilt = open("PRM:/r1/c1-Joint2:11");
    OJointValue start;
    OPENR::GetJointValue(tilt, &start);
    OPENR::SetMotorPower(opowerON);
    OPENR::EnableJointGain(tilt);
    OPENR::SetDefaultJointGain(tilt);
    if (disable) OPENR::DisableJointGain(tilt);
    for (int c = 0; c < 40; ++c) rig.runtime.cycle();
    OJointValue end;
    OPENR::GetJointValue(tilt, &end);
    EXPECT_EQ(world.joint_limp(ers7::kNeckTilt), disable);
    return std::abs(end.value - start.value) / 1e6;
  };
  const double held = run(false);
  const double limp = run(true);
  EXPECT_LT(held, 0.02) << "an enabled joint holds where it was";
  EXPECT_GT(limp, 0.1) << "the head falls on a limp neck";
}

}  // namespace

namespace {

// The third-person view draws a lit LED: the rear back light, red, seen from behind the dog.
TEST(OpenrSemantics, TheThirdPersonViewShowsLitLeds) {
  sim::DogWorld world(sim::DogWorldConfig{});
  sim::CameraRenderer outside(cv::Size{416, 320});
  auto red_pixels = [&](const sim::DogLights& lights) {
    const cv::Mat& image = outside.render(sim::third_person_scene(world, lights));
    int count = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
        if (bgr[2] > 180 && bgr[1] < 90 && bgr[0] < 90) ++count;
      }
    }
    return count;
  };
  sim::DogLights lights;
  EXPECT_EQ(red_pixels(lights), 0);
  lights.intensity[24] = 255;  // PRM:/ly-LED3:ly, the rear back light (colour)
  EXPECT_GT(red_pixels(lights), 3);
}

// What an OPEN-R program lights and raises on the simulated dog reaches the view
// (ers7-emulator --png-dir): the port's lights follow the last frame it played.
TEST(OpenrSemantics, TheSimulatedDogsLightsAreTheLastPlayedFrames) {
  sim::DogWorld world(sim::DogWorldConfig{});
  sim::SimRobotComm port(world, {false});
  EffectorFrame frame;
  frame.led[24] = 200;  // the rear back light (colour)
  frame.led[8] = 120;   // a face light, in mode B
  frame.led_mode[8] = oled3_MODE_B;
  frame.ear[1] = ojoint4_STATE1;
  alignas(OSensorFrameVectorData) unsigned char storage[sizeof(OSensorFrameVectorData)] = {};
  auto& no_sensors = *reinterpret_cast<OSensorFrameVectorData*>(storage);  // numData 0: nothing to write
  port.play_frame(frame, PowerState{}, no_sensors, 0);
  const sim::DogLights lights = port.lights();
  EXPECT_EQ(lights.intensity[24], 200);
  EXPECT_EQ(lights.intensity[8], 120);
  EXPECT_EQ(lights.mode[8], 1);
  EXPECT_EQ(lights.intensity[0], 0);
  EXPECT_EQ(lights.ear_rad[0], 0.0);
  EXPECT_EQ(lights.ear_rad[1], openr_host::kEarUpRad);
}

}  // namespace
