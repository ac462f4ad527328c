/* Host stand-in for <OPENR/OSubject.h>: the sending side of a connection. SetData
 * queues a region (taking a reference), NotifyObservers sends the queue to every
 * observer that has asserted ready; an observer that has not gets nothing. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_OSUBJECT_H
#define KLOPFDOG_OPENR_HOST_OSUBJECT_H

#include <OPENR/OStatus.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/RCRegion.h>

namespace openr_host {
struct Connection;
}

class OSubject {
 public:
  OSubject();
  ~OSubject();

  OStatus SetData(RCRegion* region);
  OStatus NotifyObservers();
  OStatus ClearBuffer();
  size_t RemainBuffer() const;
  int IsReady() const;
  int IsAllReady() const;
  int IsAnyReady() const { return IsReady(); }
  int NumberOfObservers() const { return connection_count_; }
  void SetReadyEntry(const OServiceEntry& entry) { ready_entry_ = entry; }

 private:
  friend struct openr_host::Connection;
  OSubject(const OSubject&);
  OSubject& operator=(const OSubject&);
  enum { kMaxConnections = 4, kBufferSize = 14 };

  openr_host::Connection* connections_[kMaxConnections];
  int connection_count_;
  RCRegion* queue_[kBufferSize];
  int queued_;
  OServiceEntry ready_entry_;
};

#endif
