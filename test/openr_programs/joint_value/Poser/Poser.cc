#include "Poser.h"

#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>

namespace {
struct Target {
  const char* locator;
  double degrees;
  byte p, i, d;  // standard gains (ERS-7 model information)
};
const Target kPose[Poser::kJoints] = {
    {"PRM:/r1/c1/c2-Joint2:12", 30.0, 0x08, 0x02, 0x04},         // neck pan
    {"PRM:/r1/c1/c2/c3-Joint2:13", 20.0, 0x08, 0x04, 0x02},      // neck tilt2
    {"PRM:/r1/c1/c2/c3/c4-Joint2:14", -30.0, 0x08, 0x00, 0x04},  // mouth
    {"PRM:/r6/c2-Joint2:62", -20.0, 0x0A, 0x04, 0x04},           // tail pan
};
}  // namespace

Poser::Poser() : buffers_(0) {
  for (int j = 0; j < kJoints; ++j) {
    joints_[j] = oprimitiveID_UNDEF;
    start_[j] = 0;
  }
  for (int r = 0; r < kRegions; ++r) regions_[r] = 0;
}

OStatus Poser::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  for (int j = 0; j < kJoints; ++j) {
    if (OPENR::OpenPrimitive(kPose[j].locator, &joints_[j]) != oSUCCESS) {
      OSYSPRINT(("JV error OpenPrimitive %s\n", kPose[j].locator));
      return oFAIL;
    }
    OPENR::EnableJointGain(joints_[j]);
    OPENR::SetJointGain(joints_[j], kPose[j].p, kPose[j].i, kPose[j].d, 0x0E, 0x02, 0x0F);
  }
  for (int r = 0; r < kRegions; ++r) {
    MemoryRegionID id;
    OCommandVectorData* vec;
    if (OPENR::NewCommandVectorData(kJoints, &id, &vec) != oSUCCESS) {
      OSYSPRINT(("JV error NewCommandVectorData\n"));
      return oFAIL;
    }
    vec->SetNumData(kJoints);
    for (int j = 0; j < kJoints; ++j) vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joints_[j], kFrames);
    regions_[r] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                               vec->vectorInfo.totalSize);
  }
  OPENR::SetMotorPower(opowerON);
  return oSUCCESS;
}

OStatus Poser::DoStart(const OSystemEvent&) {
  for (int j = 0; j < kJoints; ++j) {
    OJointValue value;
    if (OPENR::GetJointValue(joints_[j], &value) != oSUCCESS) {
      OSYSPRINT(("JV error GetJointValue %s\n", kPose[j].locator));
      return oFAIL;
    }
    start_[j] = value.value;
  }
  Print("start");
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Poser::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Poser::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void Poser::Print(const char* tag) {
  for (int j = 0; j < kJoints; ++j) {
    OJointValue value;
    const OStatus status = OPENR::GetJointValue(joints_[j], &value);
    OSYSPRINT(("JV %s %s target_urad %d value_urad %d ref_urad %d status %d\n", tag, kPose[j].locator,
               (int)oradians(kPose[j].degrees), (int)value.value, (int)value.refValue, (int)status));
  }
}

void Poser::Ready(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  if (buffers_ == kReadAt) Print("held");
  if (buffers_ == kReadAgainAt) Print("again");
  RCRegion* region = 0;
  for (int r = 0; r < kRegions && region == 0; ++r)
    if (regions_[r]->NumberOfReference() == 1) region = regions_[r];
  if (region == 0) {
    OSYSPRINT(("JV error no free region\n"));
    return;
  }
  OCommandVectorData* vec = (OCommandVectorData*)region->Base();
  const int ramp = kRampBuffers * kFrames;
  for (int j = 0; j < kJoints; ++j) {
    OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
    const double from = (double)start_[j];
    const double to = (double)oradians(kPose[j].degrees);
    for (int k = 0; k < kFrames; ++k) {
      const int frame = buffers_ * kFrames + k + 1;
      const double share = frame >= ramp ? 1.0 : (double)frame / (double)ramp;
      value[k].value = (slongword)(from + (to - from) * share);
    }
  }
  subject[sbjMove]->SetData(region);
  subject[sbjMove]->NotifyObservers();
  ++buffers_;
}
