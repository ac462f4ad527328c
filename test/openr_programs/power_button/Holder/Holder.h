// klopfdog test program: holds the neck's first tilt joint at -10 degrees and, on
// every buffer, prints what OPENR::GetJointValue reads and whether the power status
// says the motors are powered. Beside klopfdog's power monitor it shows the pause
// button cutting motor power: the head sinks.
#ifndef Holder_h_DEFINED
#define Holder_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/RCRegion.h>
#include "def.h"

class Holder : public OObject {
 public:
  Holder();
  virtual ~Holder() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

  static const int kFrames = 16;
  static const int kRegions = 8;  // more than the effector queue can hold

 private:
  OPrimitiveID tilt_;
  RCRegion* regions_[kRegions];
  int buffers_;
};

#endif  // Holder_h_DEFINED
