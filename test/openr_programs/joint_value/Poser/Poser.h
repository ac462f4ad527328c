// klopfdog test program: OPENR::GetJointValue. Poser reads four joints, moves them
// to a pose in 64 frames, holds it, and reads them again: the values must be the
// pose (and the joint log's), in 10^-6 rad.
#ifndef Poser_h_DEFINED
#define Poser_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/RCRegion.h>
#include "def.h"

class Poser : public OObject {
 public:
  Poser();
  virtual ~Poser() {}

  OSubject* subject[numOfSubject];
  OObserver* observer[numOfObserver];

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

  void Ready(const OReadyEvent& event);

  static const int kJoints = 4;
  static const int kFrames = 16;
  static const int kRegions = 8;       // more than the effector queue can hold
  static const int kRampBuffers = 4;   // 64 frames to the pose
  static const int kReadAt = 16;       // buffers sent before the first reading
  static const int kReadAgainAt = 24;  // and before the second

 private:
  void Print(const char* tag);

  OPrimitiveID joints_[kJoints];
  slongword start_[kJoints];
  RCRegion* regions_[kRegions];
  int buffers_;
};

#endif  // Poser_h_DEFINED
