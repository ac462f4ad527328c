/* klopfdog host OPEN-R: OSubject, the sending end of object communication. SetData
 * queues a region for the observers (taking a reference); NotifyObserver(s) sends
 * what is queued to the observers that have asserted ready. */
#ifndef KLOPFDOG_OPENR_OSUBJECT_H
#define KLOPFDOG_OPENR_OSUBJECT_H

#include <Types.h>
#include <list>
using std::list;
#include <OPENR/OPENR.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/ObjcommMessages.h>
#include <OPENR/OObserverInfo.h>
#include <OPENR/OShmPtr.h>

#ifdef SUPPORT_OBJCOMM_VERSION_10
#include <map>
using namespace std;
#endif

typedef list<OObserverInfo>::iterator ObserverIterator;
typedef list<OObserverInfo>::const_iterator ObserverConstIterator;

class OSubject {
  /* Regions queued per observer unless SetBufferSize says otherwise. */
  static const size_t DEFAULT_MAX_BUFFER_SIZE = MAX_NUM_DATA + 1;

 protected:
  SubjectID myID_;
  list<OObserverInfo> observers_;
  ONotifyMessage notifyMsg;
  size_t maxBufferSize_;
  size_t notifyUnitSize_; /* SetData calls per notification */

  /* Regions sent to observers of protocol version 1.0. */
  list<RCRegion*> sentRegions_;
  list<RCRegion*>::iterator FindRegion(MemoryRegionID id, offset_t offset);
  ONotifyMessageV10 notifyMsgV10_;
#ifdef SUPPORT_OBJCOMM_VERSION_10
  static map<OMemoryLocator, int, less<OMemoryLocator> >* pRefCounters_;
#endif

  OStatus AddObserver_V22(const OControlMessage& msg, OStatus status);
  OStatus AddObserver_V10(const OControlMessage& msg, OStatus status);
  OStatus RemoveObserver(const OControlMessage& msg, OStatus status);
  ObserverIterator findObserver(const ObserverID& id);
  ObserverConstIterator findObserver(const ObserverID& id) const;
  OStatus ReadyHandler_V22(const OReadyMessage& msg);
  void UnlockReturnedData(const OReadyMessage& msg);
  OStatus ReadyHandler_V10(const OReadyMessageV10& msg);
  void UnlockReturnedData(const OReadyMessageV10& msg);
  OStatus SendNotify(OObserverInfo&);
  OStatus SendNotifyV22(OObserverInfo&);
  OStatus SendNotifyV10(OObserverInfo&);

 private:
  OSubject(const OSubject& subject);
  OSubject& operator=(const OSubject& subject);

 protected:
  const SubjectID& SetID(const SubjectID& entry) { return myID_ = entry; }

 public:
  OSubject(void);
  ~OSubject();

  /* Set up. */
  OStatus SetReadyEntry(const OServiceEntry& readyEntry);
  const SubjectID& GetID(void) const { return myID_; }
  OStatus SetBufferSize(size_t size);
  size_t GetBufferSize(void) const { return maxBufferSize_; }
  OStatus SetNotifyUnitSize(size_t size);
  size_t GetNotifyUnitSize(void) const { return notifyUnitSize_; }

  /* Queue data for one observer or for all. */
  OStatus SetData(const OObserverInfo& info, RCRegion* r);
  OStatus SetData(const ObserverID& id, RCRegion* r);
  OStatus SetData(RCRegion* r);
  OStatus SetData(const OObserverInfo& info, const OShmPtrBase& p);
  OStatus SetData(const ObserverID& id, const OShmPtrBase& p);
  OStatus SetData(const OShmPtrBase& p);
  OStatus SetData(const OObserverInfo& info, const void* buf, size_t size);
  OStatus SetData(const ObserverID& id, const void* buf, size_t size);
  OStatus SetData(const void* buf, size_t size);
  OStatus SetData(const OObserverInfo& info, MemoryRegionID mid, u_int offset);
  OStatus SetData(const ObserverID& id, MemoryRegionID memID, u_int offset);
  OStatus SetData(MemoryRegionID memID, size_t size);
  OStatus SetData(const OObserverInfo& info, const OMemoryLocator& l);
  OStatus SetData(const ObserverID& id, const OMemoryLocator& l);
  OStatus SetData(const OMemoryLocator& l);

  /* Send what is queued. */
  OStatus NotifyObserver(const OObserverInfo& observer);
  OStatus NotifyObserver(const ObserverID& observer);
  OStatus NotifyObservers(void);

  /* Room left in the queues, and emptying them. */
  size_t RemainBuffer(const OObserverInfo& observer) const;
  size_t RemainBuffer(const ObserverID& id) const;
  size_t RemainBuffer(void) const;
  OStatus ClearBuffer(const OObserverInfo& info);
  OStatus ClearBuffer(const ObserverID& id);
  OStatus ClearBuffer();

  /* Called by the stub's Control and Ready entries. */
  OStatus ControlHandler(const OControlMessage& msg, OStatus status = oSUCCESS);
  OStatus ReadyHandler(const OReadyMessage& msg);
  OStatus ControlHandler(OControlMessage* msg) { return ControlHandler(*msg); }
  OStatus ReadyHandler(OReadyMessage* msg) { return ReadyHandler(*msg); }

  /* The observers and their ready state. */
  int NumberOfObservers(void) const;
  ObserverConstIterator begin(void) const { return observers_.begin(); }
  ObserverConstIterator end(void) const { return observers_.end(); }
  ObserverConstIterator FindObserver(const ObserverID& id) const { return findObserver(id); }
  int ReadyStatus(const ObserverID& id) const;
  int ReadyStatus(const OObserverInfo& info) const { return info.impl_->ready_flag; }
  int IsAllReady(void) const;
  int IsAnyReady(void) const;
  int IsReady(void) const { return IsAnyReady(); }
  int IsReady(const ObserverID& id) const;
  int IsReady(const OObserverInfo& info) const { return (info.impl_->ready_flag > 0); }
#ifdef SUPPORT_OBJCOMM_VERSION_10
  int NumberOfReference(const OMemoryLocator& locator) const;
  int Lock(RCRegion* r);
  int Unlock(RCRegion* r);
#endif
};

ostream& operator<<(ostream& os, const SubjectID& id);

#endif
