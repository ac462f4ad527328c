// klopfdog test program: the neck's pan joint swept by 16-frame command buffers.
// The sweep is a triangle of 0.5 degree per 8 ms frame, so the joint log shows
// whether each buffer plays its 16 frames at 8 ms each (128 ms a buffer).
#ifndef Sweep16_h_DEFINED
#define Sweep16_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/RCRegion.h>
#include "def.h"

class Sweep16 : public OObject {
 public:
  Sweep16();
  virtual ~Sweep16() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

  static const int kRegions = 8;   // more than the effector queue can hold
  static const int kBuffers = 20;  // 20 x 16 frames = 320 frames = 2.56 s
  static const int kFrames = 16;

 private:
  RCRegion* FreeRegion();
  double AngleAt(int frame) const;  // degrees, frame 0 = the sweep's first
  unsigned NowMs() const;

  OPrimitiveID pan_;
  RCRegion* regions_[kRegions];
  int sent_;  // buffers handed to the effector
  unsigned startMs_;
};

#endif  // Sweep16_h_DEFINED
