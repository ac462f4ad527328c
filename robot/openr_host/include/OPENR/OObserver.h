/* klopfdog host OPEN-R: OObserver, the receiving end of object communication. A
 * subject sends an observer nothing until it asserts ready; the buffer control
 * parameters (skip, min, max) go to the subjects when they connect. */
#ifndef KLOPFDOG_OPENR_OOBSERVER_H
#define KLOPFDOG_OPENR_OOBSERVER_H

#include <iostream>
using std::cout;
using std::endl;
#include <list>
using std::list;
#include <Types.h>
#include <OPENR/OPENR.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/ObjcommMessages.h>
#include <OPENR/ObjcommEvent.h>
#include <OPENR/DataManager.h>
#include <OPENR/MemoryMapAgent.h>
#include <OPENR/OSubjectInfo.h>

typedef list<OSubjectInfo>::iterator SubjectIterator;
typedef list<OSubjectInfo>::const_iterator SubjectConstIterator;

class OObserver {
 public:
  OObserver(void);
  virtual ~OObserver();

  /* Set up, before the connections are made. */
  OStatus SetNotifyEntry(const OServiceEntry& entry);
  void SetSkip(size_t d) {
    d_skip_ = d;
    return;
  }
  void SetBufCtrlParam(size_t skip, size_t min, size_t max) {
    d_skip_ = skip;
    d_min_ = min;
    d_max_ = max;
    return;
  }

  /* Called by the stub's Connect and Notify entries. */
  OStatus ConnectHandler(const OConnectMessage& msg, OStatus s = oSUCCESS);
  OStatus NotifyHandler(const ONotifyMessage& msg, ONotifyEvent* pEvent);
  OStatus ConnectHandler(OConnectMessage* msg) { return ConnectHandler(*msg); }
  OStatus NotifyHandler(ONotifyMessage* msg, ONotifyEvent* pEvent) { return NotifyHandler(*msg, pEvent); }

  /* Ready to all subjects, or to one. */
  OStatus AssertReady(void) { return SendReadyAll(objcommCMD_ASSERT_READY); }
  OStatus DeassertReady(void) { return SendReadyAll(objcommCMD_DEASSERT_READY); }
  OStatus AssertReady(const SubjectID& id) { return SendReady(objcommCMD_ASSERT_READY, id); }
  OStatus DeassertReady(const SubjectID& id) { return SendReady(objcommCMD_DEASSERT_READY, id); }
  OStatus AssertReady(const OSubjectInfo& info) { return SendReady(objcommCMD_ASSERT_READY, info); }
  OStatus DeassertReady(const OSubjectInfo& info) { return SendReady(objcommCMD_DEASSERT_READY, info); }

  /* The connected subjects. */
  SubjectConstIterator begin(void) const { return subjects_.begin(); }
  SubjectConstIterator end(void) const { return subjects_.end(); }

  /* The subject that sent region. */
  SubjectID FindSender(RCRegion* region) const { return dataManager_.FindSender(region); }
  int NumberOfSubjects(void) const;
  const ObserverID& GetObserverID(void) const { return myID_; } /* the older name of GetID */
  const ObserverID& GetID(void) const { return myID_; }
#ifdef DEBUG
  void Dump(unsigned int* address, size_t size);
#endif

 protected:
  void SetObserverID(const ObserverID& entry) {
    myID_ = entry;
    return;
  }
  OStatus HandleAddObserver(const OConnectMessage& msg);
  OStatus HandleRemoveObserver(const OConnectMessage& msg);
  OStatus SendControlMessage(const OConnectMessage& msg, ObjcommCommand command,
                             OControlReplyMessage* replyMsg);
  OStatus SendSelfControlMessage(const OConnectMessage& msg, ObjcommCommand command,
                                 OControlReplyMessage* replyMsg);
  OStatus SendReadyAll(int cmd);
  OStatus SendReady(int cmd, const SubjectID& subject);
  OStatus SendReady(int cmd, const OSubjectInfo& info);
  OStatus SendReadyV22(int cmd, const SubjectID& subject);
  OStatus SendReadyV10(int cmd, const SubjectID& subject);
  OStatus NotifyHandlerV22(const ONotifyMessage& msg, ONotifyEvent* pEvent);
  OStatus NotifyHandlerV10(const ONotifyMessageV10& msg, ONotifyEvent* pEvent);
  RCRegion* ExtractRegisterData(char** rptr_p, const SubjectID& subjectID);
  SubjectConstIterator findSubject(const SubjectID& id) const;
  SubjectIterator findSubject(const SubjectID& id);

  /* This observer, and its buffer control parameters. */
  ObserverID myID_;
  size_t d_skip_;
  size_t d_min_;
  size_t d_max_;

  /* The subjects, the regions received, the memory attached. */
  list<OSubjectInfo> subjects_;
  DataManager dataManager_;
  MemoryMapAgent memMapAgent_;

  /* Message buffers. */
  OReadyMessage readyMsg;
  OReadyMessageV10 readyMsgV10_;

 private:
  OObserver(const OObserver&);
  OObserver& operator=(const OObserver&);
};

::ostream& operator<<(::ostream& os, const ObserverID& observer);

#endif
