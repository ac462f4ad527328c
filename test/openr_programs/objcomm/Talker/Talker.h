// klopfdog test program: the subject of an object-to-object connection. It sends
// one note each time its observer (Listener) asserts ready, and never otherwise.
#ifndef Talker_h_DEFINED
#define Talker_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include "def.h"

class Talker : public OObject {
 public:
  Talker();
  virtual ~Talker() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

  static const int kNotes = 10;

 private:
  int sent_;
  int deasserts_;
};

#endif  // Talker_h_DEFINED
