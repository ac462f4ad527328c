// Object communication on the host: OSubject, OObserver and their events over the
// runtime's connections (CONNECT.CFG's lines, internal.hpp).
//
// A subject's SetData puts a region into the buffer of every connection of the subject;
// NotifyObserver(s) sends the buffered regions to each observer that has asserted ready,
// which then gets nothing more until it asserts ready again. An observer's AssertReady
// and DeassertReady reach the Ready entry of each subject it is connected to. Between
// objects both travel as messages, delivered by dispatch_messages after the sender has
// returned, as Aperios delivers them; a system service's end is the cycle's (H5):
// Connection::accept takes what a subject sends to the effector or the speaker.
//
// The connections live in the runtime, found from the subject or observer by address, so
// any number of observers may share a subject and any number of subjects an observer.
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/ObjcommEvent.h>

#include <cstring>
#include <vector>

#include "internal.hpp"

namespace openr_host {
namespace {

Impl* impl_or_null() {
  Runtime* runtime = Runtime::current();
  return runtime != nullptr ? &runtime->impl() : nullptr;
}

// Runs fn on every connection whose end `end` (subject_at or observer_at) is `at`.
template <typename End, typename Fn>
void for_end(End* Connection::*end, const End* at, Fn fn) {
  Impl* impl = impl_or_null();
  if (impl == nullptr) return;
  for (auto& c : impl->connections) {
    if ((*c).*end == at) fn(*c);
  }
}

template <typename Fn>
void for_subject(const OSubject* subject, Fn fn) {
  for_end(&Connection::subject_at, subject, fn);
}

template <typename Fn>
void for_observer(const OObserver* observer, Fn fn) {
  for_end(&Connection::observer_at, observer, fn);
}

void clear(Connection& c) {
  for (int i = 0; i < c.buffered; ++i) c.buffer[static_cast<std::size_t>(i)]->RemoveReference();
  c.buffered = 0;
}

// The observer's id as its subject sees it (its Notify entry), and the subject's.
ObserverID observer_id(const Connection& c) {
  return c.observer_at != nullptr ? c.observer_at->GetID() : ObserverID();
}
SubjectID subject_id(const Connection& c) {
  return c.subject_at != nullptr ? c.subject_at->GetID() : SubjectID();
}

// (Impl::messages is reserved at init: no allocation unless objects flood each other.)
void push(Impl& impl, const Message& message) { impl.messages.push_back(message); }

// Sends the connection's buffer to its observer, if it is ready and something is buffered.
bool send(Connection& c) {
  if (!c.observer_ready || c.buffered == 0) return false;
  Impl* impl = impl_or_null();
  if (impl == nullptr) return false;
  c.observer_ready = false;
  if (c.observer.is_system()) {
    for (int i = 0; i < c.buffered; ++i) c.accept(c.buffer[static_cast<std::size_t>(i)]);
    clear(c);
    return true;
  }
  Message m;
  m.kind = Message::Kind::kNotify;
  m.connection = &c;
  m.count = c.buffered;
  for (int i = 0; i < c.buffered; ++i)
    m.regions[static_cast<std::size_t>(i)] = c.buffer[static_cast<std::size_t>(i)];
  c.buffered = 0;  // the references go with the message
  push(*impl, m);
  return true;
}

void ready(Connection& c, bool assert_ready) {
  c.observer_ready = assert_ready;
  if (c.subject.is_system()) return;  // the cycle sends when it has data
  Impl* impl = impl_or_null();
  if (impl == nullptr) return;
  Message m;
  m.kind = assert_ready ? Message::Kind::kAssertReady : Message::Kind::kDeassertReady;
  m.connection = &c;
  push(*impl, m);
}

}  // namespace

void deliver_notify(Impl& impl, Connection& connection, RCRegion* const* regions, int count) {
  if (connection.observer.is_system() || connection.observer.object < 0) return;
  ObjectRecord& record = impl.objects[static_cast<std::size_t>(connection.observer.object)];
  const NotifyFn fn = record.type->notify[connection.observer.service];
  if (fn == nullptr || record.object == nullptr) return;
  ONotifyEvent event;
  event.SetIndex(connection.observer.service);
  event.SetSubjectInfo(OSubjectInfo(subject_id(connection), objcommVERSION22));
  const int n = count < MAX_NUM_DATA ? count : MAX_NUM_DATA;
  event.SetNumOfData(n);
  event.SetNumOfNotify(1);
  for (int i = 0; i < n; ++i) event.SetData(i, regions[i]);
  InObject in(impl, connection.observer.object);
  fn(*record.object, event);
}

void deliver_ready(Impl& impl, Connection& connection, bool assert_ready) {
  if (connection.subject.is_system() || connection.subject.object < 0) return;
  ObjectRecord& record = impl.objects[static_cast<std::size_t>(connection.subject.object)];
  const ReadyFn fn = record.type->ready[connection.subject.service];
  if (fn == nullptr || record.object == nullptr) return;
  const OReadyEvent event(connection.subject.service, observer_id(connection),
                          assert_ready ? objcommCMD_ASSERT_READY : objcommCMD_DEASSERT_READY);
  InObject in(impl, connection.subject.object);
  fn(*record.object, event);
}

void dispatch_messages(Impl& impl) {
  impl.delivering.clear();
  impl.delivering.swap(impl.messages);  // what these deliveries queue waits for the next call
  for (const Message& m : impl.delivering) {
    Connection& c = *m.connection;
    switch (m.kind) {
      case Message::Kind::kNotify:
        deliver_notify(impl, c, m.regions.data(), m.count);
        for (int i = 0; i < m.count; ++i) m.regions[static_cast<std::size_t>(i)]->RemoveReference();
        break;
      case Message::Kind::kAssertReady: deliver_ready(impl, c, true); break;
      case Message::Kind::kDeassertReady: deliver_ready(impl, c, false); break;
    }
  }
  impl.delivering.clear();
}

}  // namespace openr_host

using openr_host::Connection;
using openr_host::for_observer;
using openr_host::for_subject;

// ---- OSubject ----

OSubject::OSubject() : myID_(), maxBufferSize_(DEFAULT_MAX_BUFFER_SIZE), notifyUnitSize_(1) {
  if (openr_host::Impl* impl = openr_host::impl_or_null()) impl->live_subjects.push_back(this);
}

OSubject::~OSubject() {
  ClearBuffer();
  if (openr_host::Impl* impl = openr_host::impl_or_null()) std::erase(impl->live_subjects, this);
}

OStatus OSubject::SetReadyEntry(const OServiceEntry& readyEntry) {
  SetID(readyEntry);
  return oSUCCESS;
}

OStatus OSubject::SetBufferSize(size_t size) {
  if (size == 0 || size > static_cast<size_t>(Connection::kSubjectBuffer)) return oINVALID_ARG;
  maxBufferSize_ = size;
  return oSUCCESS;
}

OStatus OSubject::SetNotifyUnitSize(size_t size) {
  if (size == 0) return oINVALID_ARG;
  notifyUnitSize_ = size;
  return oSUCCESS;
}

namespace {
// One region into one connection's buffer; a full buffer drops its oldest region.
void buffer_region(Connection& c, RCRegion* r, size_t max) {
  const int limit = static_cast<int>(max);
  if (c.buffered >= limit) {
    c.buffer[0]->RemoveReference();
    for (int i = 1; i < c.buffered; ++i)
      c.buffer[static_cast<std::size_t>(i - 1)] = c.buffer[static_cast<std::size_t>(i)];
    --c.buffered;
  }
  r->AddReference();
  c.buffer[static_cast<std::size_t>(c.buffered++)] = r;
}
}  // namespace

OStatus OSubject::SetData(RCRegion* r) {
  if (r == 0) return oINVALID_ARG;
  int n = 0;
  for_subject(this, [&](Connection& c) {
    buffer_region(c, r, maxBufferSize_);
    ++n;
  });
  return oSUCCESS;
}

OStatus OSubject::SetData(const ObserverID& id, RCRegion* r) {
  if (r == 0) return oINVALID_ARG;
  bool found = false;
  for_subject(this, [&](Connection& c) {
    if (openr_host::observer_id(c) != id) return;
    buffer_region(c, r, maxBufferSize_);
    found = true;
  });
  return found ? oSUCCESS : oNOT_FOUND;
}

OStatus OSubject::SetData(const OObserverInfo& info, RCRegion* r) { return SetData(info.GetObserverID(), r); }

OStatus OSubject::SetData(const void* buf, size_t size) {
  RCRegion* r = new RCRegion(size);
  std::memcpy(r->Base(), buf, size);
  const OStatus status = SetData(r);
  r->RemoveReference();
  return status;
}

OStatus OSubject::SetData(const ObserverID& id, const void* buf, size_t size) {
  RCRegion* r = new RCRegion(size);
  std::memcpy(r->Base(), buf, size);
  const OStatus status = SetData(id, r);
  r->RemoveReference();
  return status;
}

OStatus OSubject::SetData(const OObserverInfo& info, const void* buf, size_t size) {
  return SetData(info.GetObserverID(), buf, size);
}

OStatus OSubject::NotifyObservers() {
  for_subject(this, [](Connection& c) { openr_host::send(c); });
  return oSUCCESS;
}

OStatus OSubject::NotifyObserver(const ObserverID& observer) {
  bool found = false;
  for_subject(this, [&](Connection& c) {
    if (openr_host::observer_id(c) != observer) return;
    found = true;
    openr_host::send(c);
  });
  return found ? oSUCCESS : oNOT_FOUND;
}

OStatus OSubject::NotifyObserver(const OObserverInfo& observer) {
  return NotifyObserver(observer.GetObserverID());
}

size_t OSubject::RemainBuffer() const {
  size_t least = maxBufferSize_;
  for_subject(this, [&](Connection& c) {
    const size_t left = c.buffered >= static_cast<int>(maxBufferSize_) ? 0 : maxBufferSize_ - c.buffered;
    if (left < least) least = left;
  });
  return least;
}

size_t OSubject::RemainBuffer(const ObserverID& id) const {
  size_t left = 0;
  for_subject(this, [&](Connection& c) {
    if (openr_host::observer_id(c) == id)
      left = c.buffered >= static_cast<int>(maxBufferSize_) ? 0 : maxBufferSize_ - c.buffered;
  });
  return left;
}

size_t OSubject::RemainBuffer(const OObserverInfo& observer) const {
  return RemainBuffer(observer.GetObserverID());
}

OStatus OSubject::ClearBuffer() {
  for_subject(this, [](Connection& c) { openr_host::clear(c); });
  return oSUCCESS;
}

OStatus OSubject::ClearBuffer(const ObserverID& id) {
  for_subject(this, [&](Connection& c) {
    if (openr_host::observer_id(c) == id) openr_host::clear(c);
  });
  return oSUCCESS;
}

OStatus OSubject::ClearBuffer(const OObserverInfo& info) { return ClearBuffer(info.GetObserverID()); }

int OSubject::NumberOfObservers() const {
  int n = 0;
  for_subject(this, [&](Connection&) { ++n; });
  return n;
}

int OSubject::ReadyStatus(const ObserverID& id) const {
  int status = 0;
  for_subject(this, [&](Connection& c) {
    if (openr_host::observer_id(c) == id) status = c.observer_ready ? 1 : 0;
  });
  return status;
}

int OSubject::IsReady(const ObserverID& id) const { return ReadyStatus(id) > 0 ? 1 : 0; }

int OSubject::IsAnyReady() const {
  int any = 0;
  for_subject(this, [&](Connection& c) { any |= c.observer_ready ? 1 : 0; });
  return any;
}

int OSubject::IsAllReady() const {
  int all = 1, n = 0;
  for_subject(this, [&](Connection& c) {
    ++n;
    if (!c.observer_ready) all = 0;
  });
  return n > 0 ? all : 0;
}

// ---- OObserver ----

OObserver::OObserver() : myID_(), d_skip_(0), d_min_(1), d_max_(1) {
  if (openr_host::Impl* impl = openr_host::impl_or_null()) impl->live_observers.push_back(this);
}

OObserver::~OObserver() {
  if (openr_host::Impl* impl = openr_host::impl_or_null()) std::erase(impl->live_observers, this);
}

OStatus OObserver::SetNotifyEntry(const OServiceEntry& entry) {
  SetObserverID(entry);
  return oSUCCESS;
}

OStatus OObserver::SendReadyAll(int cmd) {
  for_observer(this, [&](Connection& c) { openr_host::ready(c, cmd == objcommCMD_ASSERT_READY); });
  return oSUCCESS;
}

OStatus OObserver::SendReady(int cmd, const SubjectID& subject) {
  bool found = false;
  for_observer(this, [&](Connection& c) {
    if (openr_host::subject_id(c) != subject) return;
    found = true;
    openr_host::ready(c, cmd == objcommCMD_ASSERT_READY);
  });
  return found ? oSUCCESS : oNOT_FOUND;
}

OStatus OObserver::SendReady(int cmd, const OSubjectInfo& info) {
  return SendReady(cmd, info.GetSubjectID());
}

int OObserver::NumberOfSubjects() const {
  int n = 0;
  for_observer(this, [&](Connection&) { ++n; });
  return n;
}

// ---- the events ----

OReadyEvent::OReadyEvent(int index, ObserverID id, ObjcommCommand command)
    : sbjIndex_(index), observerID_(id), command_(command) {}
OReadyEvent::~OReadyEvent() {}
int OReadyEvent::SbjIndex() const { return sbjIndex_; }
const ObserverID& OReadyEvent::SenderID() const { return observerID_; }
bool OReadyEvent::IsAssert() const { return command_ == objcommCMD_ASSERT_READY; }
bool OReadyEvent::IsDeassert() const { return command_ == objcommCMD_DEASSERT_READY; }

const void* ONotifyEvent::Data(int i) const {
  return i >= 0 && i < nData_ && data_[i] != 0 ? data_[i]->Base() : 0;
}
const void** ONotifyEvent::Data() const {
  for (int i = 0; i < MAX_NUM_DATA; ++i) base_[i] = i < nData_ && data_[i] != 0 ? data_[i]->Base() : 0;
  return base_;
}
RCRegion* ONotifyEvent::RCData(int i) const { return i >= 0 && i < nData_ ? data_[i] : 0; }
