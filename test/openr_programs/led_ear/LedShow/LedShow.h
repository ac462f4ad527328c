// klopfdog test program: the head light (LED2) blinks and four face lights (LED3)
// ramp their intensity. Each buffer holds four values of 16 frames (128 ms) each,
// so one buffer lasts 512 ms and the effector asks for the next one that often.
#ifndef LedShow_h_DEFINED
#define LedShow_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/RCRegion.h>
#include "def.h"

class LedShow : public OObject {
 public:
  LedShow();
  virtual ~LedShow() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

  static const int kFaceLights = 4;
  static const int kLeds = 1 + kFaceLights;
  static const int kValues = 4;   // values a buffer holds for each LED
  static const int kPeriod = 16;  // frames (8 ms) each value lasts
  static const int kRegions = 8;  // more than the effector queue can hold

 private:
  void Fill(OCommandVectorData* vec);
  unsigned NowMs() const;

  OPrimitiveID leds_[kLeds];
  RCRegion* regions_[kRegions];
  int buffers_;
  unsigned lastMs_;
};

#endif  // LedShow_h_DEFINED
