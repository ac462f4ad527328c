// The runtime's insides, shared by the stand-in's source files.
#pragma once

#include <OPENR/OObserver.h>
#include <OPENR/OPower.h>
#include <OPENR/OSubject.h>
#include <OPENR/ObjcommEvent.h>
#include <OPENR/RCRegion.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "openr_host/memory_stick.hpp"
#include "openr_host/runtime.hpp"

namespace openr_host {

// The system services an object can be wired to (CONNECT.CFG's OVirtualRobotComm and
// OVirtualRobotAudioComm ends): SystemService, in openr_host/memory_stick.hpp.
inline constexpr int kSystemServiceCount = static_cast<int>(SystemService::kCount);

// A sensor vector entry's ODataType for a primitive (robot_design.cpp).
ODataType sensor_data_type(const PrimitiveInfo& info);

// Model Information for ERS-7 2.2's standard gains, the default gains (openr_api.cpp).
std::array<JointGain, klopfdog::ers7::kJointCount> standard_gains();

// One line of CONNECT.CFG: a subject end and an observer end, each an object's service
// (object = index into Impl::objects) or a SystemService (memory_stick.hpp).
struct Connection {
  // ---- the wiring (runtime.cpp init, objcomm.cpp) ----
  WireEnd subject, observer;
  int line = 0;                      // CONNECT.CFG's line
  OSubject* subject_at = nullptr;    // the object's subject (null at a system end)
  OObserver* observer_at = nullptr;  // the object's observer (null at a system end)
  bool observer_ready = false;       // the observer asserted ready and got nothing since
  // A connection to a system service: that service, and the object's end (the cycle's view).
  using RobotEnd = SystemService;
  SystemService end = SystemService::kCount;  // kCount: object to object
  int object = -1;                            // index into Impl::objects
  int service = -1;                           // the object's subject or observer index
  // What the subject has set for this observer and not yet sent (SetData, NotifyObservers).
  static constexpr int kSubjectBuffer = 14;  // the SDK's default buffer: MAX_NUM_DATA + 1
  std::array<RCRegion*, kSubjectBuffer> buffer{};
  int buffered = 0;

  // ---- the cycle's state (H5; cycle.cpp) ----
  // An effector or speaker connection's queue: queue[0] plays, the rest wait. One
  // NOTIFY carries at most MAX_NUM_DATA regions (ObjcommEvent.h), so the queue holds
  // the playing buffer and one notification's worth.
  static constexpr int kEffectorQueue = MAX_NUM_DATA + 1;
  std::array<RCRegion*, kEffectorQueue> queue{};
  int queued = 0;
  int frame = 0;                 // the next frame of queue[0] to play
  int wait_left = -1;            // frames of vectorInfo.wait still to wait before queue[0]; -1: not begun
  std::size_t sound_offset = 0;  // bytes of queue[0]'s sound already played
  bool played = false;           // a buffer has played on this connection: an empty queue is an underrun
  // A system observer (effector, speaker) takes the subject's data; false when its queue is full.
  bool accept(RCRegion* region);
  void pop();  // queue[0] is done
};

// The camera's layers (camera.cpp).
struct LayerShape {
  ODataType type;
  int width;
  int height;  // rows, the tag row included
};
inline constexpr int kImageLayers = 4;  // ofbkimageLAYER_H, _M, _L, _C
extern const std::array<LayerShape, kImageLayers> kLayerShapes;
int bands_of(ODataType type);

// A message between objects, delivered by dispatch_messages (Aperios would deliver it
// when the receiver's turn comes; never inside the sender's call).
struct Message {
  enum class Kind { kNotify, kAssertReady, kDeassertReady };
  Kind kind = Kind::kNotify;
  Connection* connection = nullptr;
  int count = 0;  // regions of a notify (each holds a reference until delivered)
  std::array<RCRegion*, Connection::kSubjectBuffer> regions{};
};

struct ObjectRecord {
  const ObjectType* type = nullptr;
  OObject* object = nullptr;
  std::vector<std::string> registered;  // service names the object registered
  bool line_start = true;               // its OSYSPRINT output is at the start of a line
};

struct PendingOp {
  bool used = false;
  int object = -1;
  Selector selector = UNDEF;
  int size = 0;
  int sent = 0;  // bytes of a send already written
  alignas(16) unsigned char message[256];
};

struct Endpoint {
  int listen_fd = -1;
  int connection_fd = -1;
  int robot_port = -1;
  int bound_port = -1;
};

struct Impl {
  std::vector<ObjectRecord> objects;
  std::vector<std::unique_ptr<Connection> > connections;
  // Messages between objects: queued while objects run, delivered by dispatch_messages.
  std::vector<Message> messages, delivering;
  int calling = -1;  // the object the runtime is calling into (-1: none), for the log's prefix
  // Every OSubject and OObserver alive. The SDK's DELETE_ALL_SUBJECT_AND_OBSERVER deletes
  // nothing (Aperios frees an object's memory with it), so destroy() deletes what is left.
  std::vector<OSubject*> live_subjects;
  std::vector<OObserver*> live_observers;
  // Every RCRegion alive that was made while the runtime ran (sdk_classes.cpp).
  std::vector<RCRegion*> live_regions;
  // The connections at each system service, in CONNECT.CFG's order.
  std::array<std::vector<Connection*>, kSystemServiceCount> system;
  std::vector<Connection*>& at(SystemService service) { return system[static_cast<std::size_t>(service)]; }
  std::vector<std::unique_ptr<unsigned char[]> > memory;  // indexed by MemoryRegionID
  static constexpr int kSensorRegions = 4;
  std::array<RCRegion*, kSensorRegions> sensor_regions{};
  RCRegion* image_region = nullptr;
  std::array<PendingOp, 16> ops{};
  std::array<Endpoint, 4> endpoints{};
  int endpoint_count = 0;

  // ---- the robot's state (cycle.cpp, openr_api.cpp) ----
  EffectorFrame effector_frame;                // what the effector plays this frame, held between
  std::int64_t frame_number = 0;               // 8 ms frames played
  std::uint16_t field_counter = 0;             // camera images taken
  std::array<OSensorValue, 2> head_ir_held{};  // the head IR's near and far, as last read on their turns
  OSensorFrameVectorData* latest_sensors = nullptr;  // the latest frame written, for GetJointValue
  int latest_sample = -1;
  struct PowerObserver {
    int object = -1;
    Selector selector = 0;
    OPowerStatus watch;
  };
  std::array<PowerObserver, 8> power_observers{};
  int power_observer_count = 0;
  OPowerStatus last_power;  // as last compared for the observers
  bool shutdown_requested = false;
  std::array<int, 128> speaker_mix{};       // one 8 ms frame at 16 kHz
  std::array<Connection*, 16> completed{};  // effector buffers that ended with a cycle's last frame
  std::array<double, klopfdog::ers7::kJointCount + kEarCount> log_angles{};
  std::array<bool, klopfdog::ers7::kJointCount>
      joint_opened{};  // OpenPrimitive'd (oprimitiveID_UNDEF's joints)
  std::array<JointGain, klopfdog::ers7::kJointCount> default_gain = standard_gains();
  unsigned sync_keys = 0;  // NewSyncKey's keys in use, a bit each
  OBootCondition boot_condition;
  OVolumeSwitch volume_switch = 0;
  // The microphones' vector (made when a Mic connection first needs one), released with the runtime.
  struct HeldRegion {
    RCRegion* region = nullptr;
    HeldRegion() = default;
    HeldRegion(const HeldRegion&) = delete;
    HeldRegion& operator=(const HeldRegion&) = delete;
    ~HeldRegion() {
      if (region != nullptr) region->RemoveReference();
    }
  } mic;

  MemoryRegionID allocate(std::size_t bytes);
  void release(MemoryRegionID id);
  int object_of(const OID& oid) const;
};

// While alive, the runtime is calling into object `object` (whose name the log shows).
class InObject {
 public:
  InObject(Impl& impl, int object) : impl_(impl), saved_(impl.calling) { impl.calling = object; }
  ~InObject() { impl_.calling = saved_; }
  InObject(const InObject&) = delete;
  InObject& operator=(const InObject&) = delete;

 private:
  Impl& impl_;
  int saved_;
};

// Calls into objects (connections.cpp): the Notify entry of the connection's observer, the
// Ready entry of its subject, each in the object's name (the log's "[Name] " prefix: calls
// into an object made any other way should hold an InObject). The cycle uses these too.
void deliver_notify(Impl& impl, Connection& connection, RCRegion* const* regions, int count);
void deliver_ready(Impl& impl, Connection& connection, bool assert_ready);
// Delivers the messages queued before the call (those they queue wait for the next call).
void dispatch_messages(Impl& impl);

OFbkImageVectorData* new_image_vector(Impl& impl, OPrimitiveID camera, MemoryRegionID* id,
                                      std::size_t* bytes);
void write_tags(OFbkImageVectorData& image, std::uint16_t field_counter);

}  // namespace openr_host
