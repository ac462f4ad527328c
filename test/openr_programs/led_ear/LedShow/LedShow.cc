#include "LedShow.h"

#include <MCOOP.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>

namespace {
const char* const kLocators[LedShow::kLeds] = {
    "PRM:/r1/c1/c2/c3/l1-LED2:l1",  // head light (color)
    "PRM:/r1/c1/c2/c3/la-LED3:la", "PRM:/r1/c1/c2/c3/lb-LED3:lb",
    "PRM:/r1/c1/c2/c3/lc-LED3:lc", "PRM:/r1/c1/c2/c3/ld-LED3:ld",
};
}

LedShow::LedShow() : buffers_(0), lastMs_(0) {
  for (int i = 0; i < kLeds; ++i) leds_[i] = oprimitiveID_UNDEF;
  for (int i = 0; i < kRegions; ++i) regions_[i] = 0;
}

unsigned LedShow::NowMs() const {
  SystemTime now;
  GetSystemTime(&now);
  return (unsigned)(now.seconds * 1000 + now.useconds / 1000);
}

OStatus LedShow::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  for (int i = 0; i < kLeds; ++i) {
    if (OPENR::OpenPrimitive(kLocators[i], &leds_[i]) != oSUCCESS) {
      OSYSPRINT(("LED error OpenPrimitive %s\n", kLocators[i]));
      return oFAIL;
    }
  }
  for (int r = 0; r < kRegions; ++r) {
    MemoryRegionID id;
    OCommandVectorData* vec;
    if (OPENR::NewCommandVectorData(kLeds, &id, &vec) != oSUCCESS) {
      OSYSPRINT(("LED error NewCommandVectorData\n"));
      return oFAIL;
    }
    vec->SetNumData(kLeds);
    vec->GetInfo(0)->Set(odataLED_COMMAND2, leds_[0], kValues);
    for (int i = 1; i < kLeds; ++i) vec->GetInfo(i)->Set(odataLED_COMMAND3, leds_[i], kValues);
    regions_[r] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset, (void*)vec,
                               vec->vectorInfo.totalSize);
  }
  OPENR::SetMotorPower(opowerON);
  OSYSPRINT(("LED opened %d lights, buffer of %d values x %d frames\n", kLeds, kValues, kPeriod));
  return oSUCCESS;
}

OStatus LedShow::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus LedShow::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus LedShow::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void LedShow::Fill(OCommandVectorData* vec) {
  OLEDCommandValue2* head = (OLEDCommandValue2*)vec->GetData(0)->value;
  for (int k = 0; k < kValues; ++k) {
    head[k].led = (k % 2 == 0) ? oledON : oledOFF;
    head[k].period = kPeriod;
  }
  for (int i = 1; i < kLeds; ++i) {
    OLEDCommandValue3* face = (OLEDCommandValue3*)vec->GetData(i)->value;
    for (int k = 0; k < kValues; ++k) {
      face[k].intensity = (sword)((buffers_ * kValues + k) * 16 % 256);
      face[k].mode = oled3_MODE_A;
      face[k].period = kPeriod;
    }
  }
}

void LedShow::Ready(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  RCRegion* region = 0;
  for (int r = 0; r < kRegions && region == 0; ++r)
    if (regions_[r]->NumberOfReference() == 1) region = regions_[r];
  if (region == 0) {
    OSYSPRINT(("LED error no free region\n"));
    return;
  }
  Fill((OCommandVectorData*)region->Base());
  subject[sbjOut]->SetData(region);
  subject[sbjOut]->NotifyObservers();
  const unsigned now = NowMs();
  OSYSPRINT(
      ("LED buffer %d ready_ms %u since_last_ms %u\n", buffers_, now, buffers_ == 0 ? 0 : now - lastMs_));
  lastMs_ = now;
  ++buffers_;
}
