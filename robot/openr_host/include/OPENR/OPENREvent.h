/* klopfdog host OPEN-R: OSystemEvent, what the system passes an object's lifecycle
 * entries (Init, Start, Stop, Destroy): the reason and its parameter (OBootParam or
 * OShutdownParam). */
#ifndef KLOPFDOG_OPENR_OPENREVENT_H
#define KLOPFDOG_OPENR_OPENREVENT_H

#include <OPENR/OPENR.h>
#include <OPENR/ObjcommEvent.h>

class OSystemEvent {
 private:
  OReason reason_;
  void* param_;
  size_t paramSize_;

 public:
  OSystemEvent(OReason reason, void* param, size_t paramSize);
  ~OSystemEvent();

  OReason Reason() const;
  const void* Param() const;
  size_t ParamSize() const;
};

#endif
