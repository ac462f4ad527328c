/* Host stand-in for <OPENR/OObserver.h>: the receiving side of a connection. A
 * subject sends nothing until the observer asserts ready, and each assertion lets
 * through one notification. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_OOBSERVER_H
#define KLOPFDOG_OPENR_HOST_OOBSERVER_H

#include <OPENR/OStatus.h>
#include <OPENR/ObjcommTypes.h>

namespace openr_host {
struct Connection;
}

class OObserver {
 public:
  OObserver();
  ~OObserver();

  OStatus AssertReady();
  OStatus DeassertReady();
  int NumberOfSubjects() const { return connection_count_; }
  void SetNotifyEntry(const OServiceEntry& entry) { notify_entry_ = entry; }

 private:
  friend struct openr_host::Connection;
  OObserver(const OObserver&);
  OObserver& operator=(const OObserver&);
  enum { kMaxConnections = 4 };

  openr_host::Connection* connections_[kMaxConnections];
  int connection_count_;
  OServiceEntry notify_entry_;
};

#endif
