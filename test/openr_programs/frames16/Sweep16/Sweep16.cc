#include "Sweep16.h"

#include <MCOOP.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>

namespace {
const char* const kPanLocator = "PRM:/r1/c1/c2-Joint2:12";
const double kDegreesPerFrame = 0.5;
const double kTop = 40.0;  // the triangle: 0 -> +40 -> -40 -> 0 degrees
}  // namespace

Sweep16::Sweep16() : pan_(oprimitiveID_UNDEF), sent_(0), startMs_(0) {
  for (int i = 0; i < kRegions; ++i) regions_[i] = 0;
}

unsigned Sweep16::NowMs() const {
  SystemTime now;
  GetSystemTime(&now);
  return (unsigned)(now.seconds * 1000 + now.useconds / 1000);
}

double Sweep16::AngleAt(int frame) const {
  const double up = kTop / kDegreesPerFrame;  // 80 frames from 0 to the top
  const double f = (double)frame;
  if (f <= up) return f * kDegreesPerFrame;
  if (f <= 3 * up) return kTop - (f - up) * kDegreesPerFrame;
  if (f <= 4 * up) return -kTop + (f - 3 * up) * kDegreesPerFrame;
  return 0.0;
}

OStatus Sweep16::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;

  if (OPENR::OpenPrimitive(kPanLocator, &pan_) != oSUCCESS) {
    OSYSPRINT(("SWEEP error OpenPrimitive %s\n", kPanLocator));
    return oFAIL;
  }
  for (int i = 0; i < kRegions; ++i) {
    MemoryRegionID id;
    OCommandVectorData* vec;
    if (OPENR::NewCommandVectorData(1, &id, &vec) != oSUCCESS) {
      OSYSPRINT(("SWEEP error NewCommandVectorData\n"));
      return oFAIL;
    }
    vec->SetNumData(1);
    vec->GetInfo(0)->Set(odataJOINT_COMMAND2, pan_, kFrames);
    regions_[i] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                               vec->vectorInfo.totalSize);
  }
  // Neck pan's standard gains (ERS-7 model information).
  OPENR::EnableJointGain(pan_);
  OPENR::SetJointGain(pan_, 0x08, 0x02, 0x04, 0x0E, 0x02, 0x0F);
  OPENR::SetMotorPower(opowerON);
  return oSUCCESS;
}

OStatus Sweep16::DoStart(const OSystemEvent&) {
  startMs_ = NowMs();
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Sweep16::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Sweep16::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

RCRegion* Sweep16::FreeRegion() {
  for (int i = 0; i < kRegions; ++i)
    if (regions_[i]->NumberOfReference() == 1) return regions_[i];
  return 0;
}

void Sweep16::Ready(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  const unsigned t = NowMs() - startMs_;
  if (sent_ == kBuffers) {
    OSYSPRINT(("SWEEP done buffers %d frames %d last_ready_ms %u\n", sent_, sent_ * kFrames, t));
    ++sent_;
    return;
  }
  if (sent_ > kBuffers) return;
  RCRegion* region = FreeRegion();
  if (region == 0) {
    OSYSPRINT(("SWEEP error no free region at buffer %d\n", sent_));
    return;
  }
  OCommandVectorData* vec = (OCommandVectorData*)region->Base();
  OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(0)->value;
  for (int k = 0; k < kFrames; ++k) value[k].value = oradians(AngleAt(sent_ * kFrames + k + 1));
  subject[sbjMove]->SetData(region);
  subject[sbjMove]->NotifyObservers();
  OSYSPRINT(("SWEEP buffer %d ready_ms %u first_deg %.1f last_deg %.1f\n", sent_, t,
             AngleAt(sent_ * kFrames + 1), AngleAt(sent_ * kFrames + kFrames)));
  ++sent_;
}
