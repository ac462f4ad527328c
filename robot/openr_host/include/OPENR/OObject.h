/* klopfdog host OPEN-R: OObject, the base of every OPEN-R object. The system calls
 * Init, Start, Stop and Destroy, which call the object's Do* methods; an object
 * registers its services (REGISTER_ALL_ENTRY) in DoInit. */
#ifndef KLOPFDOG_OPENR_OOBJECT_H
#define KLOPFDOG_OPENR_OOBJECT_H

#include <OPENR/OPENR.h>
#include <OPENR/OPENREvent.h>

class OObjectManagerProxy;
class OServiceManagerProxy;

/* Host internals: the host runtime, which sets an object's OID. */
namespace openr_host {
class Runtime;
}

class OObject {
 public:
  OObject();
  virtual ~OObject();

  void Init(const OSystemEvent& event);
  void Start(const OSystemEvent& event);
  void Stop(const OSystemEvent& event);
  void Destroy(const OSystemEvent& event);

  virtual OStatus DoInit(const OSystemEvent& event);
  virtual OStatus DoStart(const OSystemEvent& event);
  virtual OStatus DoStop(const OSystemEvent& event);
  virtual OStatus DoDestroy(const OSystemEvent& event);

 protected:
  OID myOID_;
  OStatus RegisterServiceEntry(const OServiceEntry& entry, const char* name);

 private:
  static OObjectManagerProxy objectManager_;
  static OServiceManagerProxy serviceManager_;

  /* Host internals. */
  friend class openr_host::Runtime;

  OObject(const OObject&);
  OObject& operator=(const OObject&);
};

#endif
