// The SDK classes whose insides are the library's own and have nothing of the robot
// in them: RCRegion, OShmPtrBase, OSystemEvent, the connect and control events, OTime,
// an observer's DataManager and MemoryMapAgent, the out-of-line Set of two command
// formats, and how a subject or observer id prints.
#include <OPENR/DataManager.h>
#include <OPENR/MemoryMapAgent.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/OPENREvent.h>
#include <OPENR/OShmPtrBase.h>
#include <OPENR/OSubject.h>
#include <OPENR/OTime.h>
#include <OPENR/RCRegion.h>

#include <cstring>
#include <new>
#include <vector>

#include "internal.hpp"

// ---- RCRegion ----
// On the host every region is ordinary memory: a region of its own (new RCRegion(size))
// owns a heap block; one made from a region id and a base address points into memory
// the runtime or the object allocated, which it does not free.

RCRegion::RCRegion() : refCounter_(0), status_(UNDEF), memID_(0), offset_(0), size_(0), baseAddr_(0) {}

RCRegion::RCRegion(size_t size)
    : refCounter_(1),
      status_(SELF_ALLOCATED),
      memID_(0),
      offset_(0),
      size_(size),
      baseAddr_(new char[size]) {}

RCRegion::RCRegion(MemoryRegionID memID, offset_t offset, void* baseAddr, size_t size)
    : refCounter_(1),
      status_(REFERENCE_V20),
      memID_(memID),
      offset_(offset),
      size_(size),
      baseAddr_(static_cast<char*>(baseAddr)) {}

RCRegion::~RCRegion() {
  if (IsOwner()) delete[] baseAddr_;
}

void RCRegion::AddReference() { ++refCounter_; }

void RCRegion::RemoveReference() {
  if (--refCounter_ <= 0) delete this;
}

char* RCRegion::Base() const { return baseAddr_; }
size_t RCRegion::Size() const { return size_; }
MemoryRegionID RCRegion::MemID() const { return memID_; }
offset_t RCRegion::Offset() const { return offset_; }
RCRegion::RegionType RCRegion::GetType() const { return status_; }
void RCRegion::SetSize(size_t size) { size_ = size; }
bool RCRegion::IsOwner() const { return status_ == SELF_ALLOCATED; }

// Regions made while a runtime runs are tracked: an object may keep its regions to the end
// (Aperios frees an object's memory with it), so the runtime releases what is left.
void* RCRegion::operator new(size_t size) {
  void* p = ::operator new(size);
  if (openr_host::Runtime* runtime = openr_host::Runtime::current())
    runtime->impl().live_regions.push_back(static_cast<RCRegion*>(p));
  return p;
}
void RCRegion::operator delete(void* ptr, size_t) {
  if (openr_host::Runtime* runtime = openr_host::Runtime::current())
    std::erase(runtime->impl().live_regions, static_cast<RCRegion*>(ptr));
  ::operator delete(ptr);
}

// ---- OShmPtrBase ----
// Holds one reference on its region while it points at one.

OShmPtrBase::OShmPtrBase() : pointee_(0) {}
OShmPtrBase::OShmPtrBase(const OShmPtrBase& rhs) : pointee_(rhs.pointee_) {
  if (pointee_ != 0) pointee_->AddReference();
}
OShmPtrBase::OShmPtrBase(RCRegion* p) : pointee_(p) {
  if (pointee_ != 0) pointee_->AddReference();
}
OShmPtrBase::~OShmPtrBase() { Deallocate(); }

void OShmPtrBase::Deallocate() {
  if (pointee_ != 0) pointee_->RemoveReference();
  pointee_ = 0;
}

const OShmPtrBase& OShmPtrBase::operator=(const OShmPtrBase& rhs) {
  if (rhs.pointee_ != 0) rhs.pointee_->AddReference();
  Deallocate();
  pointee_ = rhs.pointee_;
  return *this;
}

void OShmPtrBase::init() { pointee_ = 0; }

void memcpy(void* s1, const OShmPtrBase& s2, size_t size) {
  if (s2.BaseAddress() != 0) std::memcpy(s1, s2.BaseAddress(), size);
}

// A subject sends what an OShmPtrBase points at as it sends the region itself.
OStatus OSubject::SetData(const OObserverInfo& info, const OShmPtrBase& p) {
  return SetData(info, p.RCRPtr());
}
OStatus OSubject::SetData(const ObserverID& id, const OShmPtrBase& p) { return SetData(id, p.RCRPtr()); }
OStatus OSubject::SetData(const OShmPtrBase& p) { return SetData(p.RCRPtr()); }

// ---- OSystemEvent ----

OSystemEvent::OSystemEvent(OReason reason, void* param, size_t paramSize)
    : reason_(reason), param_(param), paramSize_(paramSize) {}
OSystemEvent::~OSystemEvent() {}
OReason OSystemEvent::Reason() const { return reason_; }
const void* OSystemEvent::Param() const { return param_; }
size_t OSystemEvent::ParamSize() const { return paramSize_; }

// ---- the connect and control events ----
// The service name is the caller's; the events do not own it.

OConnectEvent::OConnectEvent(int index, char* name, OConnectCmd command)
    : obsIndex_(index), subName_(name), command_(command) {}
OConnectEvent::~OConnectEvent() {}
int OConnectEvent::ObsIndex() const { return obsIndex_; }
const char* OConnectEvent::SubName() const { return subName_; }
bool OConnectEvent::IsConnect() const { return command_ == oconnectcmdCONNECT; }
bool OConnectEvent::IsDisconnect() const {
  return command_ == oconnectcmdDISCONNECT || command_ == oconnectcmdDISCONNECTALL;
}

OControlEvent::OControlEvent(int index, char* name, ObjcommCommand command)
    : sbjIndex_(index), observerID_(), subName_(name), command_(command) {}
OControlEvent::OControlEvent(int index, ObserverID id, char* name, ObjcommCommand command)
    : sbjIndex_(index), observerID_(id), subName_(name), command_(command) {}
OControlEvent::~OControlEvent() {}
int OControlEvent::SbjIndex() const { return sbjIndex_; }
const char* OControlEvent::SubName() const { return subName_; }
bool OControlEvent::IsAddObserver() const {
  return command_ == objcommCMD_ADDOBSERVER || command_ == objcommCMD_ADDOBSERVER_SELF ||
         command_ == objcommCMD_ADDOBSERVER_V22;
}
bool OControlEvent::IsRemoveObserver() const {
  return command_ == objcommCMD_REMOVEOBSERVER || command_ == objcommCMD_REMOVEOBSERVER_SELF ||
         command_ == objcommCMD_REMOVEOBSERVER_V22;
}
const ObserverID& OControlEvent::SenderID() const { return observerID_; }

// ---- a subject or observer id on a stream: "(<OID>, <selector>)" ----

ostream& operator<<(ostream& os, const ObserverID& id) {
  return os << "(" << id.oid.GetAddress() << ", " << id.selector << ")";
}

// ---- OTime ----
// A UTC clock (seconds since 1970) and the time difference in hours, -12..+12 (the
// Level 2 reference's range for OPENR::SetTime), or otimeTIME_DIF_UNDEF. The local
// time is the clock plus the difference; with no difference it is the clock.

namespace {
bool valid_time_dif(sbyte timeDif) {
  return timeDif == otimeTIME_DIF_UNDEF || (timeDif >= -12 && timeDif <= 12);
}
time_t hours(sbyte timeDif) {
  return timeDif == otimeTIME_DIF_UNDEF ? 0 : static_cast<time_t>(timeDif) * 3600;
}
}  // namespace

OTime::OTime() : clock_(0), timeDif_(otimeTIME_DIF_UNDEF) {}
OTime::OTime(time_t clock, sbyte timeDif)
    : clock_(clock), timeDif_(valid_time_dif(timeDif) ? timeDif : otimeTIME_DIF_UNDEF) {}
OTime::OTime(const OTime& time) : clock_(time.clock_), timeDif_(time.timeDif_) {}
OTime& OTime::operator=(const OTime& time) {
  clock_ = time.clock_;
  timeDif_ = time.timeDif_;
  return *this;
}

bool OTime::operator<(const OTime& rhs) const { return clock_ < rhs.clock_; }
bool OTime::operator<=(const OTime& rhs) const { return clock_ <= rhs.clock_; }
bool OTime::operator>(const OTime& rhs) const { return clock_ > rhs.clock_; }
bool OTime::operator>=(const OTime& rhs) const { return clock_ >= rhs.clock_; }
bool OTime::operator==(const OTime& rhs) const { return clock_ == rhs.clock_; }

OStatus OTime::Set(time_t clock, sbyte timeDif) {
  if (!valid_time_dif(timeDif)) return oINVALID_ARG;
  clock_ = clock;
  timeDif_ = timeDif;
  return oSUCCESS;
}
OStatus OTime::SetClock(time_t clock) {
  clock_ = clock;
  return oSUCCESS;
}
OStatus OTime::SetLocalTime(time_t localTime) {
  clock_ = localTime - hours(timeDif_);
  return oSUCCESS;
}
OStatus OTime::SetTimeDif(sbyte timeDif) {
  if (!valid_time_dif(timeDif)) return oINVALID_ARG;
  timeDif_ = timeDif;
  return oSUCCESS;
}
time_t OTime::GetClock() const { return clock_; }
time_t OTime::GetLocalTime() const { return clock_ + hours(timeDif_); }
sbyte OTime::GetTimeDif() const { return timeDif_; }

// ---- DataManager ----
// The regions an observer holds, each with the subject that sent it.

DataManager::DataManager() : dataInfo_(), iter_crrnt(dataInfo_.begin()) {}
DataManager::~DataManager() {}

void DataManager::Register(const SubjectID& subject, RCRegion* mine, RCRegion* source) {
  dataInfo_.push_back(DataInfo(subject, mine, source));
}

void DataManager::InitUnregistration() { iter_crrnt = dataInfo_.begin(); }

// The next region of subject from where the last search stopped; an empty DataInfo
// when there is none.
DataInfo DataManager::Unregister(const SubjectID& subject) {
  for (; iter_crrnt != dataInfo_.end(); ++iter_crrnt) {
    if (iter_crrnt->subject == subject) {
      const DataInfo found = *iter_crrnt;
      iter_crrnt = dataInfo_.erase(iter_crrnt);
      return found;
    }
  }
  return DataInfo();
}

void DataManager::Clear(const SubjectID& subject) {
  for (list<DataInfo>::iterator i = dataInfo_.begin(); i != dataInfo_.end();) {
    if (i->subject == subject) {
      i = dataInfo_.erase(i);
    } else {
      ++i;
    }
  }
  iter_crrnt = dataInfo_.begin();
}

void DataManager::ClearAll() {
  dataInfo_.clear();
  iter_crrnt = dataInfo_.begin();
}

SubjectID DataManager::FindSender(RCRegion* ptr) const {
  for (list<DataInfo>::const_iterator i = dataInfo_.begin(); i != dataInfo_.end(); ++i) {
    if (i->myRCRegion == ptr || i->srcRCRegion == ptr) return i->subject;
  }
  return SubjectID();
}

// ---- MemoryMapAgent ----
// One address space on the host: a region is where it was registered.

int MemoryMapAgent::numOfInstance_ = 0;
map<MemoryRegionID, void*, less<MemoryRegionID> > MemoryMapAgent::baseAddrs_;

MemoryMapAgent::MemoryMapAgent() { ++numOfInstance_; }

MemoryMapAgent::~MemoryMapAgent() {
  if (--numOfInstance_ == 0) DetachAll();
}

OStatus MemoryMapAgent::GetBaseAddress(MemoryRegionID memID, void** baseAddr) {
  const map<MemoryRegionID, void*, less<MemoryRegionID> >::const_iterator i = baseAddrs_.find(memID);
  if (i == baseAddrs_.end()) return oNOT_FOUND;
  *baseAddr = i->second;
  return oSUCCESS;
}

OStatus MemoryMapAgent::Register(MemoryRegionID memID, void* baseAddr) {
  baseAddrs_[memID] = baseAddr;
  return oSUCCESS;
}

OStatus MemoryMapAgent::DetachAll() {
  baseAddrs_.clear();
  return oSUCCESS;
}

// ---- command formats ----

void OJointCommandValue::Set(slongword val, byte kp, byte ki, byte kd) {
  value = val;
  p = kp;
  i = ki;
  d = kd;
}

void ORawJointCommandValue::Set(word sig, byte kp, byte ki, byte kd) {
  signal = sig;
  p = kp;
  i = ki;
  d = kd;
}
