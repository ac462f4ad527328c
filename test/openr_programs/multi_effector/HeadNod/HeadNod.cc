#include "HeadNod.h"

#include <OPENR/core_macro.h>

HeadNod::HeadNod() : wave_("PRM:/r1/c1/c2/c3-Joint2:13", 15.0, 20.0, 128), buffers_(0) {}

OStatus HeadNod::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  if (!wave_.Open(0x08, 0x04, 0x02)) {
    OSYSPRINT(("WAVE error cannot open PRM:/r1/c1/c2/c3-Joint2:13\n"));
    return oFAIL;
  }
  OPENR::SetMotorPower(opowerON);
  OSYSPRINT(("WAVE joint PRM:/r1/c1/c2/c3-Joint2:13 center 15.0 amplitude 20.0 period_frames 128\n"));
  return oSUCCESS;
}

OStatus HeadNod::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus HeadNod::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus HeadNod::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void HeadNod::Ready(const OReadyEvent& event) {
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
