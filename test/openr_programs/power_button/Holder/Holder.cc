#include "Holder.h"

#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OUnits.h>
#include <OPENR/core_macro.h>

namespace {
const char* const kTiltLocator = "PRM:/r1/c1-Joint2:11";
const double kHoldDegrees = -10.0;
}  // namespace

Holder::Holder() : tilt_(oprimitiveID_UNDEF), buffers_(0) {
  for (int r = 0; r < kRegions; ++r) regions_[r] = 0;
}

OStatus Holder::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  if (OPENR::OpenPrimitive(kTiltLocator, &tilt_) != oSUCCESS) {
    OSYSPRINT(("HOLD error OpenPrimitive %s\n", kTiltLocator));
    return oFAIL;
  }
  for (int r = 0; r < kRegions; ++r) {
    MemoryRegionID id;
    OCommandVectorData* vec;
    if (OPENR::NewCommandVectorData(1, &id, &vec) != oSUCCESS) {
      OSYSPRINT(("HOLD error NewCommandVectorData\n"));
      return oFAIL;
    }
    vec->SetNumData(1);
    vec->GetInfo(0)->Set(odataJOINT_COMMAND2, tilt_, kFrames);
    OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(0)->value;
    for (int k = 0; k < kFrames; ++k) value[k].value = oradians(kHoldDegrees);
    regions_[r] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                               vec->vectorInfo.totalSize);
  }
  OPENR::EnableJointGain(tilt_);
  OPENR::SetJointGain(tilt_, 0x0A, 0x04, 0x02, 0x0E, 0x02, 0x0F);
  OPENR::SetMotorPower(opowerON);
  return oSUCCESS;
}

OStatus Holder::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Holder::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Holder::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void Holder::Ready(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  OJointValue value;
  OPENR::GetJointValue(tilt_, &value);
  OPowerStatus power;
  OPENR::GetPowerStatus(&power);
  OSYSPRINT(("HOLD buffer %d value_deg %.2f motor_power %d\n", buffers_, degrees(value.value / 1000000.0),
             (power.robotStatus & orsbMOTOR_POWER) ? 1 : 0));
  RCRegion* region = 0;
  for (int r = 0; r < kRegions && region == 0; ++r)
    if (regions_[r]->NumberOfReference() == 1) region = regions_[r];
  if (region == 0) {
    OSYSPRINT(("HOLD error no free region\n"));
    return;
  }
  subject[sbjMove]->SetData(region);
  subject[sbjMove]->NotifyObservers();
  ++buffers_;
}
