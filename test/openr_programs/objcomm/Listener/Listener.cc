#include "Listener.h"

#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>

#include "TalkNote.h"

namespace {
unsigned NowMs() {
  SystemTime now;
  GetSystemTime(&now);
  return (unsigned)(now.seconds * 1000 + now.useconds / 1000);
}
}  // namespace

Listener::Listener() : ticks_(0), heldSince_(-1), expected_(1) {}

OStatus Listener::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  return oSUCCESS;
}

OStatus Listener::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Listener::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Listener::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void Listener::NotifyWords(const ONotifyEvent& event) {
  for (int i = 0; i < event.NumOfData(); ++i) {
    const TalkNote* note = (const TalkNote*)event.Data(i);
    OSYSPRINT(("LISTEN got seq %d text %s sent_ms %u ms %u%s\n", note->seq, note->text, note->sentMs, NowMs(),
               note->seq == expected_ ? "" : " OUT-OF-ORDER"));
    expected_ = note->seq + 1;
  }
  if (heldSince_ >= 0) OSYSPRINT(("LISTEN error a note came while ready was held\n"));
  heldSince_ = ticks_;
}

void Listener::NotifyTick(const ONotifyEvent& event) {
  observer[event.ObsIndex()]->AssertReady();
  ++ticks_;
  if (heldSince_ >= 0 && ticks_ - heldSince_ >= kHoldTicks) {
    heldSince_ = -1;
    observer[obsWords]->AssertReady();
  }
}
