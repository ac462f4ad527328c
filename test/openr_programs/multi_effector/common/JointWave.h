// A sine wave for one Joint2 primitive, written into 16-frame command buffers.
// HeadNod and TailWag both use it, each on its own joint and with its own period,
// each through its own subject connected to OVirtualRobotComm's Effector.
#ifndef JointWave_h_DEFINED
#define JointWave_h_DEFINED

#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OUnits.h>
#include <OPENR/RCRegion.h>
#include <math.h>

class JointWave {
 public:
  static const int kRegions = 8;  // more than the effector queue can hold
  static const int kFrames = 16;

  JointWave(const char* locator, double centerDeg, double amplitudeDeg, int periodFrames)
      : locator_(locator),
        center_(centerDeg),
        amplitude_(amplitudeDeg),
        period_(periodFrames),
        joint_(oprimitiveID_UNDEF),
        frame_(0) {
    for (int i = 0; i < kRegions; ++i) regions_[i] = 0;
  }

  // Opens the joint, sets its gains and makes the buffers; false on a failure.
  bool Open(byte p, byte i, byte d) {
    if (OPENR::OpenPrimitive(locator_, &joint_) != oSUCCESS) return false;
    for (int r = 0; r < kRegions; ++r) {
      MemoryRegionID id;
      OCommandVectorData* vec;
      if (OPENR::NewCommandVectorData(1, &id, &vec) != oSUCCESS) return false;
      vec->SetNumData(1);
      vec->GetInfo(0)->Set(odataJOINT_COMMAND2, joint_, kFrames);
      regions_[r] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                                 vec->vectorInfo.totalSize);
    }
    OPENR::EnableJointGain(joint_);
    OPENR::SetJointGain(joint_, p, i, d, 0x0E, 0x02, 0x0F);
    return true;
  }

  // The next 16 frames of the wave in a region the effector no longer holds, or 0.
  RCRegion* Next() {
    RCRegion* region = 0;
    for (int r = 0; r < kRegions && region == 0; ++r)
      if (regions_[r]->NumberOfReference() == 1) region = regions_[r];
    if (region == 0) return 0;
    OCommandVectorData* vec = (OCommandVectorData*)region->Base();
    OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(0)->value;
    for (int k = 0; k < kFrames; ++k, ++frame_) {
      const double phase = 2.0 * 3.14159265358979323846 * (double)frame_ / (double)period_;
      value[k].value = oradians(center_ + amplitude_ * sin(phase));
    }
    return region;
  }

  int Frames() const { return frame_; }

 private:
  const char* locator_;
  double center_;
  double amplitude_;
  int period_;
  OPrimitiveID joint_;
  RCRegion* regions_[kRegions];
  int frame_;
};

#endif  // JointWave_h_DEFINED
