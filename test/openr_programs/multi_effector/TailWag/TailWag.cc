#include "TailWag.h"

#include <OPENR/core_macro.h>

TailWag::TailWag() : wave_("PRM:/r6/c2-Joint2:62", 0.0, 25.0, 64), buffers_(0) {}

OStatus TailWag::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  if (!wave_.Open(0x0A, 0x04, 0x04)) {
    OSYSPRINT(("WAVE error cannot open PRM:/r6/c2-Joint2:62\n"));
    return oFAIL;
  }
  OPENR::SetMotorPower(opowerON);
  OSYSPRINT(("WAVE joint PRM:/r6/c2-Joint2:62 center 0.0 amplitude 25.0 period_frames 64\n"));
  return oSUCCESS;
}

OStatus TailWag::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus TailWag::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus TailWag::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void TailWag::Ready(const OReadyEvent& event) {
  if (!event.IsAssert()) return;
  RCRegion* region = wave_.Next();
  if (region == 0) {
    OSYSPRINT(("WAVE error no free region\n"));
    return;
  }
  subject[sbjMove]->SetData(region);
  subject[sbjMove]->NotifyObservers();
  ++buffers_;
  if (buffers_ % 8 == 0) OSYSPRINT(("WAVE buffers %d frames %d\n", buffers_, wave_.Frames()));
}
