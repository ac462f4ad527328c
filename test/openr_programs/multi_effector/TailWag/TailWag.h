// klopfdog test program: the tail's pan joint wags, a 0.512 s sine wave.
#ifndef TailWag_h_DEFINED
#define TailWag_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include "JointWave.h"
#include "def.h"

class TailWag : public OObject {
 public:
  TailWag();
  virtual ~TailWag() {}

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

#endif  // TailWag_h_DEFINED
