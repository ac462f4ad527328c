// klopfdog test program: a disabled joint gain leaves the joint limp. LimpNeck
// holds the neck's first tilt joint at -10 degrees, disables its gain while still
// commanding -10 (the head sinks under its weight), then enables it again (the
// head comes back). It prints what OPENR::GetJointValue reads on every buffer.
#ifndef LimpNeck_h_DEFINED
#define LimpNeck_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/RCRegion.h>
#include "def.h"

class LimpNeck : public OObject {
 public:
  LimpNeck();
  virtual ~LimpNeck() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

  static const int kFrames = 16;
  static const int kRegions = 8;     // more than the effector queue can hold
  static const int kDisableAt = 12;  // buffers (128 ms each) held before the gain goes off
  static const int kEnableAt = 24;   // and before it comes back
  static const int kEndAt = 40;

 private:
  void SetGain();

  OPrimitiveID tilt_;
  RCRegion* regions_[kRegions];
  int buffers_;
};

#endif  // LimpNeck_h_DEFINED
