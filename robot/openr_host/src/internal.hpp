// The runtime's insides, shared by the stand-in's source files.
#pragma once

#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/RCRegion.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "openr_host/runtime.hpp"

namespace openr_host {

// One wire of CONNECT.CFG between an object and the robot.
struct Connection {
  enum class RobotEnd { kSensor, kImage, kEffector };
  RobotEnd end = RobotEnd::kSensor;
  int object = -1;   // index into Impl::objects
  int service = -1;  // the object's subject or observer index
  bool observer_ready = false;
  // The effector's queue: buffers waiting to be played (one ahead of the playing one).
  static constexpr int kEffectorQueue = 1;
  std::array<RCRegion*, kEffectorQueue> queue{};
  int queued = 0;

  void attach(OSubject& subject) { subject.connections_[subject.connection_count_++] = this; }
  void attach(OObserver& observer) { observer.connections_[observer.connection_count_++] = this; }
  // The subject's data, for the effector; false when its queue is full.
  bool accept(RCRegion* region);
};

struct ObjectRecord {
  const ObjectType* type = nullptr;
  OObject* object = nullptr;
  std::vector<std::string> registered;  // service names the object registered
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
  Connection* sensor = nullptr;
  Connection* image = nullptr;
  Connection* effector = nullptr;
  std::vector<std::unique_ptr<unsigned char[]> > memory;  // indexed by MemoryRegionID
  static constexpr int kSensorRegions = 4;
  std::array<RCRegion*, kSensorRegions> sensor_regions{};
  RCRegion* image_region = nullptr;
  std::array<PendingOp, 16> ops{};
  std::array<Endpoint, 4> endpoints{};
  int endpoint_count = 0;

  MemoryRegionID allocate(std::size_t bytes);
  void release(MemoryRegionID id);
  int object_of(const OID& oid) const;
};

}  // namespace openr_host
