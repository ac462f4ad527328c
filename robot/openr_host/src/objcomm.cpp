// The stand-in's object communication: OObject, OSubject, OObserver, RCRegion,
// OFbkImage, the system log, and the ERS-7 robot design.
#include <OPENR/OFbkImage.h>
#include <OPENR/OObject.h>
#include <OPENR/OSyslog.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "internal.hpp"

// RCRegion and OSystemEvent: sdk_classes.cpp.

// ---- OObject ----

OObject::OObject() = default;
OObject::~OObject() = default;
void OObject::Init(const OSystemEvent& event) { DoInit(event); }
void OObject::Start(const OSystemEvent& event) { DoStart(event); }
void OObject::Stop(const OSystemEvent& event) { DoStop(event); }
void OObject::Destroy(const OSystemEvent& event) { DoDestroy(event); }
OStatus OObject::DoInit(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoStart(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoStop(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoDestroy(const OSystemEvent&) { return oSUCCESS; }

OStatus OObject::RegisterServiceEntry(const OServiceEntry&, const char* name) {
  openr_host::Runtime* runtime = openr_host::Runtime::current();
  if (runtime == nullptr) return oFAIL;
  auto& impl = runtime->impl();
  const int index = impl.object_of(myOID_);
  if (index < 0) return oINVALID_OID;
  impl.objects[static_cast<std::size_t>(index)].registered.emplace_back(name);
  return oSUCCESS;
}

// ---- OSubject ----

OSubject::OSubject() : connections_(), connection_count_(0), queue_(), queued_(0) {}
OSubject::~OSubject() { ClearBuffer(); }

OStatus OSubject::SetData(RCRegion* region) {
  if (queued_ == kBufferSize) return oFULL_OF_QUEUE;
  region->AddReference();
  queue_[queued_++] = region;
  return oSUCCESS;
}

OStatus OSubject::NotifyObservers() {
  bool sent = false;
  for (int c = 0; c < connection_count_; ++c) {
    openr_host::Connection* connection = connections_[c];
    if (!connection->observer_ready) continue;
    for (int i = 0; i < queued_; ++i) connection->accept(queue_[i]);
    connection->observer_ready = false;
    sent = true;
  }
  if (sent) ClearBuffer();
  return oSUCCESS;
}

OStatus OSubject::ClearBuffer() {
  for (int i = 0; i < queued_; ++i) queue_[i]->RemoveReference();
  queued_ = 0;
  return oSUCCESS;
}

size_t OSubject::RemainBuffer() const { return static_cast<size_t>(kBufferSize - queued_); }

int OSubject::IsReady() const {
  for (int c = 0; c < connection_count_; ++c) {
    if (connections_[c]->observer_ready) return 1;
  }
  return 0;
}

int OSubject::IsAllReady() const {
  for (int c = 0; c < connection_count_; ++c) {
    if (!connections_[c]->observer_ready) return 0;
  }
  return connection_count_ > 0 ? 1 : 0;
}

// ---- OObserver ----

OObserver::OObserver() : connections_(), connection_count_(0) {}
OObserver::~OObserver() = default;

OStatus OObserver::AssertReady() {
  for (int c = 0; c < connection_count_; ++c) connections_[c]->observer_ready = true;
  return oSUCCESS;
}

OStatus OObserver::DeassertReady() {
  for (int c = 0; c < connection_count_; ++c) connections_[c]->observer_ready = false;
  return oSUCCESS;
}

// ---- OFbkImage ----

OFbkImage::OFbkImage(OFbkImageInfo* info, byte* data, OFbkImageBand band)
    : image_(nullptr), width_(0), height_(0), skip_(0) {
  constexpr int kBands = 3;  // odataFBK_YCrCb: Y, Cr, Cb
  if (info == nullptr || data == nullptr || band > ofbkimageBAND_Cb) return;
  width_ = static_cast<int>(info->width);
  height_ = static_cast<int>(info->height);
  skip_ = (kBands - 1) * width_;
  image_ = data + band * width_;
}

// ---- the system log ----

namespace {
int vlog(const char* prefix, const char* format, va_list args, bool newline) {
  openr_host::Runtime* runtime = openr_host::Runtime::current();
  if (runtime != nullptr && !runtime->log_to_stderr()) return 0;
  std::fputs(prefix, stderr);
  const int n = std::vfprintf(stderr, format, args);
  if (newline) std::fputc('\n', stderr);
  return n;
}
}  // namespace

int osysprint(const char* format, ...) {
  va_list args;
  va_start(args, format);
  const int n = vlog("", format, args, false);
  va_end(args);
  return n;
}

int osyslog(int priority, const char* format, ...) {
  static const char* const kPrefix[] = {"[syslog] ", "[syslog error] ", "[syslog warning] ",
                                        "[syslog info] "};
  va_list args;
  va_start(args, format);
  const int n = vlog(kPrefix[priority >= 1 && priority <= 3 ? priority : 0], format, args, true);
  va_end(args);
  return n;
}

// ---- the ERS-7 robot design ----

namespace openr_host {
namespace {
using K = PrimitiveKind;
using S = SensorChannel;
constexpr int ch(S s) { return static_cast<int>(s); }
const PrimitiveInfo kDesign[] = {
    {"PRM:/r2/c1-Joint2:21", K::kJoint, 0},
    {"PRM:/r2/c1/c2-Joint2:22", K::kJoint, 1},
    {"PRM:/r2/c1/c2/c3-Joint2:23", K::kJoint, 2},
    {"PRM:/r4/c1-Joint2:41", K::kJoint, 3},
    {"PRM:/r4/c1/c2-Joint2:42", K::kJoint, 4},
    {"PRM:/r4/c1/c2/c3-Joint2:43", K::kJoint, 5},
    {"PRM:/r3/c1-Joint2:31", K::kJoint, 6},
    {"PRM:/r3/c1/c2-Joint2:32", K::kJoint, 7},
    {"PRM:/r3/c1/c2/c3-Joint2:33", K::kJoint, 8},
    {"PRM:/r5/c1-Joint2:51", K::kJoint, 9},
    {"PRM:/r5/c1/c2-Joint2:52", K::kJoint, 10},
    {"PRM:/r5/c1/c2/c3-Joint2:53", K::kJoint, 11},
    {"PRM:/r1/c1-Joint2:11", K::kJoint, 12},
    {"PRM:/r1/c1/c2-Joint2:12", K::kJoint, 13},
    {"PRM:/r1/c1/c2/c3-Joint2:13", K::kJoint, 14},
    {"PRM:/r6/c1-Joint2:61", K::kJoint, 15},
    {"PRM:/r6/c2-Joint2:62", K::kJoint, 16},
    {"PRM:/r1/c1/c2/c3/c4-Joint2:14", K::kJoint, 17},
    {"PRM:/a1-Sensor:a1", K::kSensor, ch(S::kAccelForward)},
    {"PRM:/a2-Sensor:a2", K::kSensor, ch(S::kAccelLeft)},
    {"PRM:/a3-Sensor:a3", K::kSensor, ch(S::kAccelUp)},
    {"PRM:/p1-Sensor:p1", K::kSensor, ch(S::kChestIr)},
    {"PRM:/r1/c1/c2/c3/t1-Sensor:t1", K::kSensor, ch(S::kHeadTouch)},
    {"PRM:/t4-Sensor:t4", K::kSensor, ch(S::kBackFrontTouch)},
    {"PRM:/t3-Sensor:t3", K::kSensor, ch(S::kBackMiddleTouch)},
    {"PRM:/t2-Sensor:t2", K::kSensor, ch(S::kBackRearTouch)},
    {"PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5", K::kSensor, ch(S::kChin)},
    {"PRM:/r1/c1/c2/c3/p1-Sensor:p1", K::kSensor, ch(S::kHeadNearIr)},
    {"PRM:/r1/c1/c2/c3/p2-Sensor:p2", K::kSensor, ch(S::kHeadFarIr)},
    {"PRM:/r2/c1/c2/c3/c4-Sensor:24", K::kSensor, ch(S::kPawLeftFront)},
    {"PRM:/r4/c1/c2/c3/c4-Sensor:44", K::kSensor, ch(S::kPawRightFront)},
    {"PRM:/r3/c1/c2/c3/c4-Sensor:34", K::kSensor, ch(S::kPawLeftBack)},
    {"PRM:/r5/c1/c2/c3/c4-Sensor:54", K::kSensor, ch(S::kPawRightBack)},
    {"PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1", K::kCamera, 0},
};
constexpr int kDesignCount = static_cast<int>(sizeof kDesign / sizeof kDesign[0]);
}  // namespace

const PrimitiveInfo* primitive_info(OPrimitiveID id) {
  return id < static_cast<OPrimitiveID>(kDesignCount) ? &kDesign[id] : nullptr;
}

int design_count() { return kDesignCount; }

int find_primitive(const char* locator) {
  for (int i = 0; i < kDesignCount; ++i) {
    if (std::strcmp(kDesign[i].locator, locator) == 0) return i;
  }
  return -1;
}

bool Connection::accept(RCRegion* region) {
  if (end != RobotEnd::kEffector || queued == kEffectorQueue) return false;
  region->AddReference();
  queue[static_cast<std::size_t>(queued++)] = region;
  Runtime::current()->record(CallKind::kCommandBuffer);
  return true;
}

}  // namespace openr_host
