#include "Talker.h"

#include <MCOOP.h>
#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <stdio.h>

#include "TalkNote.h"

namespace {
unsigned NowMs() {
  SystemTime now;
  GetSystemTime(&now);
  return (unsigned)(now.seconds * 1000 + now.useconds / 1000);
}
}  // namespace

Talker::Talker() : sent_(0), deasserts_(0) {}

OStatus Talker::DoInit(const OSystemEvent&) {
  NEW_ALL_SUBJECT_AND_OBSERVER;
  REGISTER_ALL_ENTRY;
  SET_ALL_READY_AND_NOTIFY_ENTRY;
  return oSUCCESS;
}

OStatus Talker::DoStart(const OSystemEvent&) {
  ENABLE_ALL_SUBJECT;
  ASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Talker::DoStop(const OSystemEvent&) {
  DISABLE_ALL_SUBJECT;
  DEASSERT_READY_TO_ALL_OBSERVER;
  return oSUCCESS;
}

OStatus Talker::DoDestroy(const OSystemEvent&) {
  DELETE_ALL_SUBJECT_AND_OBSERVER;
  return oSUCCESS;
}

void Talker::Ready(const OReadyEvent& event) {
  if (!event.IsAssert()) {
    ++deasserts_;
    return;
  }
  if (sent_ == kNotes) {
    OSYSPRINT(("TALK done sent %d observers %d\n", sent_, subject[sbjWords]->NumberOfObservers()));
    ++sent_;
    return;
  }
  if (sent_ > kNotes) return;
  TalkNote note;
  note.seq = sent_ + 1;
  note.sentMs = NowMs();
  sprintf(note.text, "note-%d", note.seq);
  // Flow control: the observer's ready is what allows this send.
  if (!subject[sbjWords]->IsReady()) OSYSPRINT(("TALK error Ready() but observer not ready\n"));
  subject[sbjWords]->SetData(&note, sizeof(note));
  subject[sbjWords]->NotifyObservers();
  OSYSPRINT(("TALK sent seq %d ms %u\n", note.seq, note.sentMs));
  ++sent_;
}
