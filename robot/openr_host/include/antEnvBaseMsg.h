/* klopfdog's host OPEN-R SDK: <antEnvBaseMsg.h>, the base of every message to the
 * ANT network stack, and the reference to the stack itself.
 *
 * Send is asynchronous: the stack answers by calling the sender's entry _selector
 * with the completed message, which the entry gets back with Receive. Call waits
 * for the answer. */
#ifndef _antEnvBaseMsg_H_
#define _antEnvBaseMsg_H_

#include <TID.h>
#include <antModuleRef.h>
#include <antTypes.h>

/* A message as an entry receives it. The SDK's header relies on <antEnvMsg.h>
 * having defined this first; it is defined here too (the same way), so that this
 * header stands alone. */
#ifndef ANTENVMSG
#define ANTENVMSG void*
#endif

/* The stack's own entries. */
enum { Entry_antEnv_Initialize = 0, Entry_antEnv_HartBeat, Entry_antEnv_External, antEnv_numEntries };

class MAV_Dispatcher;

/* Names a stack: by OID, by dispatcher or by name ("IPStack"). */
class antStackRef {
 public:
  antStackRef();
  antStackRef(const OID& oid_);
  antStackRef(const MAV_Dispatcher* disp_);
  antStackRef(char* name_); /* defined by the metaspace's ANT library (on the host, its runtime) */
  antStackRef& operator=(const antStackRef& ref_);
  ~antStackRef();

  OID& get_oid();
  MAV_Dispatcher* get_disp();

  bool IsValid();

 private:
  OID oid;
  MAV_Dispatcher* disp;
};

inline antStackRef::antStackRef() : disp(0) { oid.MakeInvalid(); }
inline antStackRef::antStackRef(const OID& oid_) : oid(oid_), disp(0) {}
inline antStackRef::antStackRef(const MAV_Dispatcher* disp_) : disp((MAV_Dispatcher*)disp_) {
  oid.MakeInvalid();
}

inline antStackRef& antStackRef::operator=(const antStackRef& ref_) {
  if (&ref_ != this) {
    oid = ref_.oid;
    disp = ref_.disp;
  }
  return *this;
}

inline OID& antStackRef::get_oid() { return oid; }
inline MAV_Dispatcher* antStackRef::get_disp() { return disp; }
inline bool antStackRef::IsValid() { return oid.IsValid() || disp != 0; }

enum antEnvMsgInvocation { ANTENVMSG_SEND = 0, ANTENVMSG_CALL };

/* Where an answer goes: an object and its entry. */
class antEnvMsgContInfo : public TID {
 public:
  antEnvMsgContInfo() : TID() {}
  antEnvMsgContInfo(TID& _tid) : TID(_tid) {}
  antEnvMsgContInfo(OID _target, uint32 _selector) : TID(_target, _selector) {}

  OID GetOID() { return TID::GetMailer(); }
  uint32 GetSelector() { return TID::GetValue(); }
};

struct antEnvMsg {
 public:
  /* where it goes: an entry of the stack, a module (none: the stack itself), an operation */
  Selector dstSelector;
  antModuleRef dstModule;
  int32 dstOperation;

  OID sender;

  int32 msgSize;

  /* where the answer goes */
  antEnvMsgInvocation invocationType;
  antEnvMsgContInfo contInfo;

  /* the sender's own, handed back with the answer */
  void* continuation;

 public:
  antEnvMsg() {}
  antEnvMsg(antEnvMsg& _msg);
  antEnvMsg(int32 _operation, Selector selector = Entry_antEnv_External);
  antEnvMsg(antModuleRef _module, int32 _operation, Selector selector = Entry_antEnv_External);

  antEnvMsg& operator=(antEnvMsg& _msg);

  antError Reply();

#ifndef ANT_INTERNAL
  antError Send(antStackRef _target, OID& _sender, int32 _selector, int _msgSize);
  antError Call(antStackRef _dest, int _msgSize);
  static antEnvMsg* Receive(ANTENVMSG _msg);

  int32 GetOperation();
  OID& GetSender();
#endif

 private:
  static boolean myOIDValid;
  static OID myOID;
};

inline antEnvMsg::antEnvMsg(antEnvMsg& _msg) { *this = _msg; }

inline antEnvMsg::antEnvMsg(antModuleRef _module, int32 _operation, Selector _selector)
    : dstSelector(_selector), dstModule(_module), dstOperation(_operation) {}

inline antEnvMsg::antEnvMsg(int32 _operation, Selector _selector)
    : dstSelector(_selector), dstOperation(_operation) {}

inline antEnvMsg& antEnvMsg::operator=(antEnvMsg& _msg) {
  dstSelector = _msg.dstSelector;
  dstModule = _msg.dstModule;
  dstOperation = _msg.dstOperation;
  msgSize = _msg.msgSize;
  invocationType = _msg.invocationType;
  contInfo = _msg.contInfo;
  sender = _msg.sender;
  continuation = _msg.continuation;
  return *this;
}

#endif
