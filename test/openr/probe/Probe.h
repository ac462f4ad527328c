// A small OPEN-R object for the robot-semantics tests (test_robot_semantics.cpp): two
// effector subjects (joints, LEDs and ears), a sensor observer and a power observer.
// It sends what the test queues and records what it receives, written as an SDK
// program would be (C++98).
#ifndef KLOPFDOG_TEST_PROBE_H
#define KLOPFDOG_TEST_PROBE_H

#include <OPENR/ODataFormats.h>
#include <OPENR/OFbkImage.h>
#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OPower.h>
#include <OPENR/OSubject.h>
#include <OPENR/ObjcommEvent.h>
#include <OPENR/RCRegion.h>

#include "def.h"

class Probe : public OObject {
 public:
  Probe();
  virtual ~Probe() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void ReadyMove(const OReadyEvent& event);
  void ReadyLights(const OReadyEvent& event);
  void ReadySpeaker(const OReadyEvent& event);
  void NotifyMic(const ONotifyEvent& event);
  void NotifySensor(const ONotifyEvent& event);
  void NotifyImage(const ONotifyEvent& event);
  void PowerChanged(void* message);

  enum { kRegions = 4, kMaxReadies = 64, kMaxPower = 16 };
  // What the test hands in: a region per subject, filled by the test, sent by send().
  RCRegion* move[kRegions];
  RCRegion* lights[kRegions];
  OCommandVectorData* move_vector(int i) { return reinterpret_cast<OCommandVectorData*>(move[i]->Base()); }
  OCommandVectorData* lights_vector(int i) {
    return reinterpret_cast<OCommandVectorData*>(lights[i]->Base());
  }
  void send_move(int first, int count);  // SetData regions first..first+count-1, then NotifyObservers
  void send_lights(int i);
  // The speaker: two sound vectors of one sound each, kSoundBytes of data.
  enum { kSoundBytes = 1024 };
  RCRegion* sound[2];
  OSoundVectorData* sound_vector(int i) { return reinterpret_cast<OSoundVectorData*>(sound[i]->Base()); }
  void send_sound(int i);
  int speaker_readies;
  long speaker_ready_frame;
  int mic_notifies;
  size_t mic_bytes;
  word mic_rate, mic_channels;
  // What the probe saw.
  int move_readies;
  int lights_readies;
  long move_ready_frame[kMaxReadies];  // the runtime's frame count at each Ready
  int sensor_notifies;
  // The head IR in the latest sensor vector: [0] near, [1] far; each of its four frames.
  OPrimitiveID ir_id[2];
  longword ir_frame_number;
  slongword ir_value[2][4];
  word ir_signal[2][4];
  // The latest camera image, as OFbkImage reads each layer (H, M, L with BAND_Y, C with BAND_CDT).
  int images;
  int layers;
  struct Layer {
    ODataType type;
    int width, height, skip;
    bool valid;
    word field_counter;
    byte first_pixel, last_pixel_row, tag_byte2;
    bool hpf_band_valid;  // BAND_Y_HH reads (layer H only)
  } layer[4];
  int power_notifies;
  OPowerStatus power[kMaxPower];
  bool observe_power;  // ObservePowerStatus in DoStart
  OPowerStatus power_watch;
  long (*frames_now)();  // the test's clock: frames played so far
};

#endif
