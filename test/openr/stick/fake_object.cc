/* A small OPEN-R object for the memory-stick loader's tests, built as a .bin would be
 * (an ELF shared object with the ABI tag and the well-known entry; linked with
 * --wrap=fopen as mkbin links). FAKE_ROLE picks what it is:
 *   1: FakeSubject, subject FakeSubject.Text.char.S: on each ASSERT_READY it sends one
 *      line, "hello N".
 *   2: FakeObserver, observer FakeObserver.Text.char.O: appends each line it is sent to
 *      /MS/RECEIVED.TXT, then asserts ready again (the first three times).
 * Each also has a service it never connects, as Sony's ObjectComm samples do. C++98. */
#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/OSyslog.h>
#include <OPENR/ObjcommEvent.h>
#include <stdio.h>
#include <string.h>
#include <openr_host/object_type.hpp>

namespace {

const int kSubjects = 1, kObservers = 1;

class FakeObject : public OObject {
 public:
  FakeObject() : sent_(0), received_(0) {
    subject[0] = 0;
    observer[0] = 0;
  }
  OSubject* subject[kSubjects];
  OObserver* observer[kObservers];

  virtual OStatus DoInit(const OSystemEvent&) {
    subject[0] = new OSubject();
    observer[0] = new OObserver();
    RegisterServiceEntry(OServiceEntry(myOID_, 4), kSubjectService);
    RegisterServiceEntry(OServiceEntry(myOID_, 6), kObserverService);
    subject[0]->SetReadyEntry(OServiceEntry(myOID_, 5));
    observer[0]->SetNotifyEntry(OServiceEntry(myOID_, 7));
    return oSUCCESS;
  }
  virtual OStatus DoStart(const OSystemEvent&) {
    observer[0]->AssertReady();
    return oSUCCESS;
  }
  virtual OStatus DoStop(const OSystemEvent&) {
    OSYSPRINT(("stopping after %d sent, %d received\n", sent_, received_));
    return oSUCCESS;
  }
  virtual OStatus DoDestroy(const OSystemEvent&) {
    delete subject[0];
    delete observer[0];
    subject[0] = 0;
    observer[0] = 0;
    return oSUCCESS;
  }
  void Ready(const OReadyEvent& event) {
    if (!event.IsAssert()) return;
    char text[32];
    snprintf(text, sizeof text, "hello %d", ++sent_);
    subject[0]->SetData(text, strlen(text) + 1);
    subject[0]->NotifyObservers();
  }
  void Notify(const ONotifyEvent& event) {
    for (int i = 0; i < event.NumOfData(); ++i) {
      FILE* file = fopen("/MS/RECEIVED.TXT", "a");
      if (file == 0) {
        OSYSLOG1((osyslogERROR, "cannot open /MS/RECEIVED.TXT"));
        return;
      }
      fprintf(file, "%s\n", static_cast<const char*>(event.Data(i)));
      fclose(file);
      ++received_;
    }
    if (received_ < 3) observer[0]->AssertReady();
  }

  static const char* const kSubjectService;
  static const char* const kObserverService;

 private:
  int sent_, received_;
};

#if FAKE_ROLE == 1
const char* const FakeObject::kSubjectService = "FakeSubject.Text.char.S";
const char* const FakeObject::kObserverService = "FakeSubject.Unused.char.O";
const char* const kName = "FakeSubject";
#else
const char* const FakeObject::kSubjectService = "FakeObserver.Unused.char.S";
const char* const FakeObject::kObserverService = "FakeObserver.Text.char.O";
const char* const kName = "FakeObserver";
#endif

OObject* make() { return new FakeObject(); }
OSubject* subject_at(OObject& o, int i) { return static_cast<FakeObject&>(o).subject[i]; }
OObserver* observer_at(OObject& o, int i) { return static_cast<FakeObject&>(o).observer[i]; }
void ready(OObject& o, const OReadyEvent& e) { static_cast<FakeObject&>(o).Ready(e); }
void notify(OObject& o, const ONotifyEvent& e) { static_cast<FakeObject&>(o).Notify(e); }

const char* const kSubjectServices[] = {FakeObject::kSubjectService};
const char* const kObserverServices[] = {FakeObject::kObserverService};
const openr_host::ReadyFn kReady[] = {ready};
const openr_host::NotifyFn kNotify[] = {notify};
const Selector kExtraSelectors[] = {UNDEF};
const openr_host::ExtraFn kExtra[] = {0};
const openr_host::ControlFn kControl[] = {0};
const openr_host::ConnectFn kConnect[] = {0};

const openr_host::ObjectType kType = {
    kName,   make, kSubjects,       kSubjectServices, kReady,     kObservers,  kObserverServices,
    kNotify, 0,    kExtraSelectors, kExtra,           subject_at, observer_at, kControl,
    kConnect};

}  // namespace

extern "C" {
const char openr_host_abi[] = OPENR_HOST_ABI;
const openr_host::ObjectType* openr_host_object_type() { return &kType; }
}
