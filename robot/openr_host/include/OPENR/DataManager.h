/* klopfdog host OPEN-R: DataManager, an observer's record of the regions it has
 * received: which subject sent each, and the sender's own region. */
#ifndef KLOPFDOG_OPENR_DATAMANAGER_H
#define KLOPFDOG_OPENR_DATAMANAGER_H

#include <list>
using std::list;
#include <Types.h>
#include <OPENR/OPENR.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/RCRegion.h>

struct DataInfo {
  SubjectID subject;
  RCRegion* myRCRegion;  /* the observer's region */
  RCRegion* srcRCRegion; /* the subject's region it stands for */

  DataInfo() : subject(), myRCRegion(0), srcRCRegion(0) {}
  DataInfo(const SubjectID& s, RCRegion* r, RCRegion* o) : subject(s), myRCRegion(r), srcRCRegion(o) {}
};

class DataManager {
 protected:
  list<DataInfo> dataInfo_;
  list<DataInfo>::iterator iter_crrnt;

 private:
  DataManager(const DataManager&);
  DataManager& operator=(const DataManager&);

 public:
  DataManager();
  ~DataManager();

  void Register(const SubjectID&, RCRegion*, RCRegion*);
  void InitUnregistration();
  DataInfo Unregister(const SubjectID&);
  void Clear(const SubjectID& subject);
  void ClearAll();
  /* The subject that sent ptr. */
  SubjectID FindSender(RCRegion* ptr) const;
};

#endif
