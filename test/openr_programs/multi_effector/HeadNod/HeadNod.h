// klopfdog test program: the neck's second tilt joint nods, a 1.024 s sine wave.
#ifndef HeadNod_h_DEFINED
#define HeadNod_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include "JointWave.h"
#include "def.h"

class HeadNod : public OObject {
 public:
  HeadNod();
  virtual ~HeadNod() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

 private:
  JointWave wave_;
  int buffers_;
};

#endif  // HeadNod_h_DEFINED
