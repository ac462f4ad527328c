/* klopfdog's host OPEN-R SDK: <UDPEndpointMsg.h>, the operations of a UDP endpoint
 * of the ANT stack. The host's stack declares them but does not carry them out:
 * it creates TCP endpoints only. */
#ifndef _UDPEndpointMsg_H_
#define _UDPEndpointMsg_H_

#include <IPAddress.h>
#include <antEnvMsg.h>
#include <openr_host/ant_msg.h>

enum UDPEndpointError {
  UDP_SUCCESS = 0,
  UDP_FAIL = 1,

  UDP_CONNECTION_CLOSED = 2,
  UDP_CONNECTION_BUSY = 3,

  UDP_ADDRESSINUSE = 4,
  UDP_ADDRESSERROR = 5,

  UDP_PORT_UNREACHABLE = 6,
  UDP_PROTOCOL_UNREACHABLE = 7,
  UDP_HOST_UNREACHABLE = 8,
  UDP_NETWORK_UNREACHABLE = 9,
  UDP_MESSAGE_TOO_LONG = 10,
  UDP_TTL_EXCEEDED = 11,
  UDP_TIME_EXCEEDED = 12,

  UDP_BUFFER_INVALID = 13,

  UDP_OPERATION_INVALID = 14,
  UDP_OPERATION_UNKNOWN = 15,

  UDP_WOULDBLOCK = 16
};

enum UDPEndpointOperation {
  UDPEndpoint_Operation_Bind = 0,
  UDPEndpoint_Operation_Connect = 1,
  UDPEndpoint_Operation_Send = 2,
  UDPEndpoint_Operation_Receive = 3,
  UDPEndpoint_Operation_Close = 4
#ifdef USE_MULTICAST
  ,
  UDPEndpoint_Operation_SetMulticastLoop = 5,
  UDPEndpoint_Operation_SetMulticastTTL = 6,
  UDPEndpoint_Operation_AddMembership = 7,
  UDPEndpoint_Operation_DropMembership = 8
#endif
  ,
  UDPEndpoint_Operation_SetBlockingMode = 9,
  UDPEndpoint_Operation_ReadyForRead = 10,
  UDPEndpoint_Operation_ReadyForWrite = 11,
  UDPEndpoint_Operation_Address = 12,
  UDPEndpoint_Operation_ResetConnect = 13
};

#ifdef DEBUG
/* Prints a UDP error's name. */
#define PERRORCASE(a) \
  case a: _os << #a; break

inline OSTREAM& operator<<(OSTREAM& _os, UDPEndpointError _error) {
  switch (_error) {
    PERRORCASE(UDP_SUCCESS);
    PERRORCASE(UDP_FAIL);
    PERRORCASE(UDP_CONNECTION_CLOSED);
    PERRORCASE(UDP_CONNECTION_BUSY);
    PERRORCASE(UDP_ADDRESSINUSE);
    PERRORCASE(UDP_ADDRESSERROR);
    PERRORCASE(UDP_PORT_UNREACHABLE);
    PERRORCASE(UDP_PROTOCOL_UNREACHABLE);
    PERRORCASE(UDP_HOST_UNREACHABLE);
    PERRORCASE(UDP_NETWORK_UNREACHABLE);
    PERRORCASE(UDP_MESSAGE_TOO_LONG);
    PERRORCASE(UDP_TTL_EXCEEDED);
    PERRORCASE(UDP_TIME_EXCEEDED);
    PERRORCASE(UDP_BUFFER_INVALID);
    PERRORCASE(UDP_OPERATION_INVALID);
    PERRORCASE(UDP_OPERATION_UNKNOWN);
    default: _os << "Unknow(" << (int)_error << ")";
  }
  return _os;
}
#endif

/* As in TCPEndpointMsg.h, fields are initialised, not assigned. */

OPENR_HOST_ENDPOINT_BASE_MSG(UDP);

namespace openr_host {
/* Messages that differ from another only in their operation: Bind and Connect (an
 * address and a port), ReadyForRead and ReadyForWrite (the answer's ready). */
template <UDPEndpointOperation kOperation>
struct UDPEndpointEndMsg : public UDPEndpointBaseMsg, public EndpointEnd {
  UDPEndpointEndMsg() {}
  UDPEndpointEndMsg(antModuleRef& _module, IPAddress _address, Port _port)
      : UDPEndpointBaseMsg(_module, kOperation), EndpointEnd(_address, _port) {}
};

/* Send and Receive: the peer's end and a buffer. */
template <UDPEndpointOperation kOperation>
struct UDPEndpointBufferMsg : public UDPEndpointBaseMsg, public EndpointEnd {
  byte* buffer;
  int size;

  UDPEndpointBufferMsg() {}
  UDPEndpointBufferMsg(antModuleRef& _module, IPAddress _address, Port _port, byte* _buffer, int _size)
      : UDPEndpointBaseMsg(_module, kOperation), EndpointEnd(_address, _port), buffer(_buffer), size(_size) {}
};

template <UDPEndpointOperation kOperation>
struct UDPEndpointReadyMsg : public UDPEndpointBaseMsg {
  boolean ready;

  UDPEndpointReadyMsg() {}
  UDPEndpointReadyMsg(antModuleRef& _module) : UDPEndpointBaseMsg(_module, kOperation) {}
};
}  // namespace openr_host

struct UDPEndpointBindMsg : public openr_host::UDPEndpointEndMsg<UDPEndpoint_Operation_Bind> {
  UDPEndpointBindMsg() {}
  UDPEndpointBindMsg(antModuleRef& _module, IPAddress _address, Port _port)
      : UDPEndpointEndMsg(_module, _address, _port) {}
};

/* Fixes the peer of later sends. */
struct UDPEndpointConnectMsg : public openr_host::UDPEndpointEndMsg<UDPEndpoint_Operation_Connect> {
  UDPEndpointConnectMsg() {}
  UDPEndpointConnectMsg(antModuleRef& _module, IPAddress _address, Port _port)
      : UDPEndpointEndMsg(_module, _address, _port) {}
};

/* The address and port are the receiver's; IP_ADDR_ANY and IP_PORT_ANY: the connected
 * peer. */
struct UDPEndpointSendMsg : public openr_host::UDPEndpointBufferMsg<UDPEndpoint_Operation_Send> {
  UDPEndpointSendMsg() {}
  UDPEndpointSendMsg(antModuleRef& _module, byte* _buffer, int _size)
      : UDPEndpointBufferMsg(_module, IP_ADDR_ANY, IP_PORT_ANY, _buffer, _size) {}
  UDPEndpointSendMsg(antModuleRef& _module, IPAddress _address, Port _port, byte* _buffer, int _size)
      : UDPEndpointBufferMsg(_module, _address, _port, _buffer, _size) {}
};

/* Answered with the sender's address and port. */
struct UDPEndpointReceiveMsg : public openr_host::UDPEndpointBufferMsg<UDPEndpoint_Operation_Receive> {
  UDPEndpointReceiveMsg() {}
  UDPEndpointReceiveMsg(antModuleRef& _module, byte* _buffer, int _size)
      : UDPEndpointBufferMsg(_module, IP_ADDR_ANY, IP_PORT_ANY, _buffer, _size) {}
};

struct UDPEndpointCloseMsg : public UDPEndpointBaseMsg {
  bool linger;
  int lingerTime;

  UDPEndpointCloseMsg() {}
  UDPEndpointCloseMsg(antModuleRef& _module, bool _linger = false, int _lingerTime = 0)
      : UDPEndpointBaseMsg(_module, UDPEndpoint_Operation_Close), linger(_linger), lingerTime(_lingerTime) {}
};

struct UDPEndpointReadyForReadMsg
    : public openr_host::UDPEndpointReadyMsg<UDPEndpoint_Operation_ReadyForRead> {
  UDPEndpointReadyForReadMsg() {}
  UDPEndpointReadyForReadMsg(antModuleRef& _module) : UDPEndpointReadyMsg(_module) {}
};

OPENR_HOST_ENDPOINT_FIELD_MSG(UDPEndpointBaseMsg, UDPEndpointSetBlockingModeMsg,
                              UDPEndpoint_Operation_SetBlockingMode, bool, blocking);

struct UDPEndpointReadyForWriteMsg
    : public openr_host::UDPEndpointReadyMsg<UDPEndpoint_Operation_ReadyForWrite> {
  UDPEndpointReadyForWriteMsg() {}
  UDPEndpointReadyForWriteMsg(antModuleRef& _module) : UDPEndpointReadyMsg(_module) {}
};

struct UDPEndpointAddressMsg : public UDPEndpointBaseMsg, public openr_host::EndpointEnds {
  UDPEndpointAddressMsg() {}
  UDPEndpointAddressMsg(antModuleRef& _module) : UDPEndpointBaseMsg(_module, UDPEndpoint_Operation_Address) {}
};

/* Undoes a connect. */
struct UDPEndpointResetConnectMsg : public UDPEndpointBaseMsg {
  UDPEndpointResetConnectMsg() {}
  UDPEndpointResetConnectMsg(antModuleRef& _module)
      : UDPEndpointBaseMsg(_module, UDPEndpoint_Operation_ResetConnect) {}
};

#ifdef USE_MULTICAST

OPENR_HOST_ENDPOINT_FIELD_MSG(UDPEndpointBaseMsg, UDPEndpointSetMulticastLoopMsg,
                              UDPEndpoint_Operation_SetMulticastLoop, Boolean, enable);

OPENR_HOST_ENDPOINT_FIELD_MSG(UDPEndpointBaseMsg, UDPEndpointSetMulticastTTLMsg,
                              UDPEndpoint_Operation_SetMulticastTTL, byte, ttl);

namespace openr_host {
/* AddMembership and DropMembership: a group and the interface that joins or leaves it. */
template <UDPEndpointOperation kOperation>
struct UDPEndpointMembershipMsg : public UDPEndpointBaseMsg {
  IPAddress multiaddr;
  IPAddress interface;

  UDPEndpointMembershipMsg() {}
  UDPEndpointMembershipMsg(antModuleRef& _module, IPAddress _multiaddr, IPAddress _interface)
      : UDPEndpointBaseMsg(_module, kOperation), multiaddr(_multiaddr), interface(_interface) {}
};
}  // namespace openr_host

struct UDPEndpointAddMembershipMsg
    : public openr_host::UDPEndpointMembershipMsg<UDPEndpoint_Operation_AddMembership> {
  UDPEndpointAddMembershipMsg() {}
  UDPEndpointAddMembershipMsg(antModuleRef& _module, IPAddress multiaddr, IPAddress interface)
      : UDPEndpointMembershipMsg(_module, multiaddr, interface) {}
};

struct UDPEndpointDropMembershipMsg
    : public openr_host::UDPEndpointMembershipMsg<UDPEndpoint_Operation_DropMembership> {
  UDPEndpointDropMembershipMsg() {}
  UDPEndpointDropMembershipMsg(antModuleRef& _module, IPAddress multiaddr, IPAddress interface)
      : UDPEndpointMembershipMsg(_module, multiaddr, interface) {}
};

#endif

#endif
