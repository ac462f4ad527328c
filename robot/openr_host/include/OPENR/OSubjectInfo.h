/* klopfdog host OPEN-R: OSubjectInfo, a subject as an observer sees it: its id and
 * the protocol version it speaks. */
#ifndef KLOPFDOG_OPENR_OSUBJECTINFO_H
#define KLOPFDOG_OPENR_OSUBJECTINFO_H

#include <OPENR/ObjcommTypes.h>

class OSubjectInfo : public SubjectID {
 public:
  OSubjectInfo() : SubjectID(), version_(objcommVERSION_UNDEF) {}
  OSubjectInfo(const SubjectID& id, ObjcommVersion v) : SubjectID(id), version_(v) {}

  const SubjectID& GetSubjectID() const { return *this; }
  ObjcommVersion GetVersion() const { return version_; }

 private:
  friend class OObserver;
  void SetSubjectID(const SubjectID& id) { *(SubjectID*)this = id; }
  void SetVersion(ObjcommVersion v) { version_ = v; }

  ObjcommVersion version_;
};

#endif
