/* Host stand-in for the ANT stack's <antEnvMsg.h> (the SDK's antEnvBaseMsg.h): the
 * base of every message to the network stack. Send is asynchronous: the stack
 * replies by calling the object's entry `selector` with the completed message,
 * which the handler gets back with Receive. Call is synchronous. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_ANTENVMSG_H
#define KLOPFDOG_OPENR_HOST_ANTENVMSG_H

#include <OID.h>
#include <antTypes.h>

#define ANTENVMSG void*

class antStackRef {
 public:
  antStackRef() : valid_(false) {}
  explicit antStackRef(const char* name);
  bool IsValid() const { return valid_; }

 private:
  bool valid_;
};

enum antEnvMsgInvocation { ANTENVMSG_SEND = 0, ANTENVMSG_CALL };

struct antEnvMsg {
  Selector dstSelector;
  antModuleRef dstModule;
  int32 dstOperation;
  OID sender;
  int32 msgSize;
  antEnvMsgInvocation invocationType;
  void* continuation;

  antEnvMsg()
      : dstSelector(UNDEF), dstOperation(0), msgSize(0), invocationType(ANTENVMSG_SEND), continuation(0) {}
  antEnvMsg(antModuleRef module, int32 operation)
      : dstSelector(UNDEF),
        dstModule(module),
        dstOperation(operation),
        msgSize(0),
        invocationType(ANTENVMSG_SEND),
        continuation(0) {}

  antError Send(antStackRef target, OID& sender, int32 selector, int msgSize);
  antError Call(antStackRef target, int msgSize);
  static antEnvMsg* Receive(ANTENVMSG msg);
};

#endif
