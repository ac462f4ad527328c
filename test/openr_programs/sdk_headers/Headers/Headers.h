// klopfdog test program: the SDK's headers beyond those the robot's objects need, each used
// as a program of the time used it, in DoStart:
//   OPENR/OList.h          a fixed list: push, pop, insert, erase, iterate, overflow
//   OPENR/OCalendarTime.h  a clock and time zone to a date and back, RFC 2822, day of week
//   OPENR/ODataArchive.h   the stick's TEST.ODA: find by name and kind, read, change, save
//   OPENR/ODebug.h         PRINTF always; DPRINTF only with OPENR_DEBUG
//   ObjectEntryTable.h     ENTRY_UNDEF links (the runtime's Prologue)
#ifndef Headers_h_DEFINED
#define Headers_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include "def.h"

class Headers : public OObject {
 public:
  Headers() {}
  virtual ~Headers() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

 private:
  void UseList();
  void UseCalendar();
  void UseArchive();
  void UseDebug();
};

#endif  // Headers_h_DEFINED
