/* Host only: what the generated host stub tells the runtime about an OPEN-R
 * object: how to make one, its services, and its entry points. On the robot
 * stubgen2's stub and Aperios do this. C++98, because the object's stub includes it. */
#ifndef KLOPFDOG_OPENR_HOST_OBJECT_TYPE_HPP
#define KLOPFDOG_OPENR_HOST_OBJECT_TYPE_HPP

#include <OPENR/OObject.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>
#include <OPENR/ObjcommEvent.h>

class OControlEvent;
class OConnectEvent;

// The loader's contract with an object's .bin (an ELF shared object the host SDK's mkbin
// links): extern "C" symbols it finds with dlsym.
//   openr_host_abi: a NUL-terminated string, OPENR_HOST_ABI of the SDK that linked it; the
//     loader refuses a .bin whose tag differs (an object built for another ABI). mkbin's glue.
//   openr_host_ocf: the object's .ocf line as mkbin checked it
//     ("object NAME STACK HEAP SCHED cache|nocache tlb|notlb user|kernel"). mkbin's glue.
//   openr_host_object_type: returns the object's ObjectType. stubgen2's stub (weak).
#define OPENR_HOST_ABI "klopfdog-openr-host-1"
#if defined(__GNUC__)
#define OPENR_HOST_WEAK __attribute__((weak))
#else
#define OPENR_HOST_WEAK
#endif

namespace openr_host {
struct ObjectType;
}

extern "C" {
extern const char openr_host_abi[];
extern const char openr_host_ocf[];
OPENR_HOST_WEAK const openr_host::ObjectType* openr_host_object_type();
}

namespace openr_host {

typedef const ObjectType* (*ObjectTypeEntry)();  // the type of openr_host_object_type

typedef OObject* (*MakeObject)();
typedef void (*ReadyFn)(OObject&, const OReadyEvent&);
typedef void (*NotifyFn)(OObject&, const ONotifyEvent&);
typedef void (*ExtraFn)(OObject&, void*);
typedef OSubject* (*SubjectAt)(OObject&, int);
typedef OObserver* (*ObserverAt)(OObject&, int);
typedef OStatus (*ControlFn)(OObject&, const OControlEvent&);  // stub.cfg's Control function of a subject
typedef OStatus (*ConnectFn)(OObject&, const OConnectEvent&);  // stub.cfg's Connect function of an observer

struct ObjectType {
  const char* name;
  MakeObject make;
  int subjects;
  const char* const* subject_services;
  const ReadyFn* ready;
  int observers;
  const char* const* observer_services;
  const NotifyFn* notify;
  int extras;
  const Selector* extra_selectors;
  const ExtraFn* extra;
  SubjectAt subject_at;
  ObserverAt observer_at;
  const ControlFn* control;  // per subject; 0 where stub.cfg says null
  const ConnectFn* connect;  // per observer; 0 where stub.cfg says null
};

}  // namespace openr_host

#endif
