/* klopfdog's host OPEN-R SDK: what the messages to the ANT stack (antEnvInternalMsg.h,
 * TCPEndpointMsg.h, UDPEndpointMsg.h) have in common, written once. Not one of the SDK's
 * headers: a program names only the messages, which keep the SDK's names, members and
 * constructors. */
#ifndef KLOPFDOG_OPENR_HOST_ANT_MSG_H
#define KLOPFDOG_OPENR_HOST_ANT_MSG_H

#include <IPAddress.h>
#include <antEnvBaseMsg.h>

namespace openr_host {

/* A message whose answer carries an error (an antError, or an endpoint protocol's),
 * kFail until the stack or the endpoint replies. */
template <class Error, Error kFail>
struct ReplyMsg : public antEnvMsg {
  Error error;

  ReplyMsg() : antEnvMsg(), error(kFail) {}
  ReplyMsg(antModuleRef& _module, int32 _operation) : antEnvMsg(_module, _operation), error(kFail) {}
  ReplyMsg(int32 _operation, Selector _selector) : antEnvMsg(_operation, _selector), error(kFail) {}

  antError Reply(Error _error) {
    error = _error;
    return antEnvMsg::Reply();
  }
};

/* Both ends of a connection, local first, as the messages that carry them hold them.
 * The fields are initialised rather than assigned, which keeps C++11 compilers from
 * warning about IPAddress's implicit assignment. */
struct EndpointEnds {
  IPAddress lAddress;
  Port lPort;
  IPAddress fAddress;
  Port fPort;

  EndpointEnds() : lPort(0), fPort(0) {}
  EndpointEnds(IPAddress _lAddress, Port _lPort, IPAddress _fAddress, Port _fPort)
      : lAddress(_lAddress), lPort(_lPort), fAddress(_fAddress), fPort(_fPort) {}
};

/* One end: an address and a port (UDP's bind, connect, send and receive). */
struct EndpointEnd {
  IPAddress address;
  Port port;

  EndpointEnd() : port(0) {}
  EndpointEnd(IPAddress _address, Port _port) : address(_address), port(_port) {}
};

}  // namespace openr_host

/* Defines the base of one protocol's messages, PEndpointBaseMsg (TCPEndpointBaseMsg,
 * UDPEndpointBaseMsg), over its PEndpointError, P_FAIL and PEndpointOperation. */
#define OPENR_HOST_ENDPOINT_BASE_MSG(P)                                                 \
  struct P##EndpointBaseMsg : public openr_host::ReplyMsg<P##EndpointError, P##_FAIL> { \
    P##EndpointBaseMsg() {}                                                             \
    P##EndpointBaseMsg(antModuleRef& _module, P##EndpointOperation _operation)          \
        : openr_host::ReplyMsg<P##EndpointError, P##_FAIL>(_module, _operation) {}      \
  }

/* Defines an operation's message of one field, Name(module, field), over Base (a
 * protocol's PEndpointBaseMsg). */
#define OPENR_HOST_ENDPOINT_FIELD_MSG(Base, Name, kOperation, Type, field)                     \
  struct Name : public Base {                                                                  \
    Type field;                                                                                \
                                                                                               \
    Name() {}                                                                                  \
    Name(antModuleRef& _module, Type _##field) : Base(_module, kOperation), field(_##field) {} \
  }

#endif
