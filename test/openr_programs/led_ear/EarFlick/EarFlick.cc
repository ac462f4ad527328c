#include "EarFlick.h"

#include <MCOOP.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>

namespace {
const char* const kLocators[EarFlick::kEars] = {
    "PRM:/r1/c1/c2/c3/e5-Joint4:15",  // left ear
    "PRM:/r1/c1/c2/c3/e6-Joint4:16",  // right ear
};
}

EarFlick::EarFlick() : buffers_(0), lastMs_(0) {
  for (int i = 0; i < kEars; ++i) ears_[i] = oprimitiveID_UNDEF;
  for (int i = 0; i < kRegions; ++i) regions_[i] = 0;
}

unsigned EarFlick::NowMs() const {
  SystemTime now;
  GetSystemTime(&now);
  return (unsigned)(now.seconds * 1000 + now.useconds / 1000);
}

OStatus EarFlick::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  for (int i = 0; i < kEars; ++i) {
    if (OPENR::OpenPrimitive(kLocators[i], &ears_[i]) != oSUCCESS) {
      OSYSPRINT(("EAR error OpenPrimitive %s\n", kLocators[i]));
      return oFAIL;
    }
  }
  for (int r = 0; r < kRegions; ++r) {
    MemoryRegionID id;
    OCommandVectorData* vec;
    if (OPENR::NewCommandVectorData(kEars, &id, &vec) != oSUCCESS) {
      OSYSPRINT(("EAR error NewCommandVectorData\n"));
      return oFAIL;
    }
    vec->SetNumData(kEars);
    for (int i = 0; i < kEars; ++i) {
      vec->GetInfo(i)->Set(odataJOINT_COMMAND4, ears_[i], kValues);
      OJointCommandValue4* value = (OJointCommandValue4*)vec->GetData(i)->value;
      value[0].value = ojoint4_STATE1;
      value[0].period = kPeriod;
      value[1].value = ojoint4_STATE0;
      value[1].period = kPeriod;
    }
    regions_[r] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                               vec->vectorInfo.totalSize);
  }
  OPENR::SetMotorPower(opowerON);
  OSYSPRINT(("EAR opened %d ears, buffer of %d values x %d frames\n", kEars, kValues, kPeriod));
  return oSUCCESS;
}

OStatus EarFlick::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus EarFlick::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus EarFlick::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void EarFlick::Ready(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  RCRegion* region = 0;
  for (int r = 0; r < kRegions && region == 0; ++r)
    if (regions_[r]->NumberOfReference() == 1) region = regions_[r];
  if (region == 0) {
    OSYSPRINT(("EAR error no free region\n"));
    return;
  }
  subject[sbjOut]->SetData(region);
  subject[sbjOut]->NotifyObservers();
  const unsigned now = NowMs();
  OSYSPRINT(
      ("EAR buffer %d ready_ms %u since_last_ms %u\n", buffers_, now, buffers_ == 0 ? 0 : now - lastMs_));
  lastMs_ = now;
  ++buffers_;
}
