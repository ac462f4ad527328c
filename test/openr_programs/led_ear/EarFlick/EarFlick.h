// klopfdog test program: the ears (Joint4) flick. Each buffer holds two values for
// each ear, STATE1 then STATE0, 32 frames (256 ms) each: one buffer lasts 512 ms.
#ifndef EarFlick_h_DEFINED
#define EarFlick_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/RCRegion.h>
#include "def.h"

class EarFlick : public OObject {
 public:
  EarFlick();
  virtual ~EarFlick() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

  static const int kEars = 2;
  static const int kValues = 2;
  static const int kPeriod = 32;
  static const int kRegions = 8;  // more than the effector queue can hold

 private:
  unsigned NowMs() const;

  OPrimitiveID ears_[kEars];
  RCRegion* regions_[kRegions];
  int buffers_;
  unsigned lastMs_;
};

#endif  // EarFlick_h_DEFINED
