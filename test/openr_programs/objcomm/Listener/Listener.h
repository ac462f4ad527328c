// klopfdog test program: the observer of an object-to-object connection. It holds
// its ready back for four sensor frames (4 x 32 ms) after each note, so Talker's
// notes come no faster than that if Talker honours AssertReady.
#ifndef Listener_h_DEFINED
#define Listener_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include "def.h"

class Listener : public OObject {
 public:
  Listener();
  virtual ~Listener() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void NotifyWords(const ONotifyEvent& event);
  void NotifyTick(const ONotifyEvent& event);

  static const int kHoldTicks = 4;

 private:
  int ticks_;
  int heldSince_;  // tick of the note not yet answered, -1 when none
  int expected_;   // the next sequence number
};

#endif  // Listener_h_DEFINED
