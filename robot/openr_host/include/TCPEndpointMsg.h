/* klopfdog's host OPEN-R SDK: <TCPEndpointMsg.h>, the operations of a TCP endpoint
 * of the ANT stack. Each is a message sent to the endpoint (dstModule); the answer
 * carries its error and, for a receive, sizeMin set to the bytes received. On the
 * host the endpoint is a real socket (loopback). */
#ifndef _TCPEndpointMsg_H_
#define _TCPEndpointMsg_H_

#include <IPAddress.h>
#include <antEnvMsg.h>
#include <openr_host/ant_msg.h>

enum TCPEndpointError {
  TCP_SUCCESS = 0,
  TCP_FAIL = 1,

  TCP_CONNECTION_CLOSED = 2,
  TCP_CONNECTION_RESET = 3,
  TCP_CONNECTION_TIMEOUT = 4,
  TCP_CONNECTION_BUSY = 5,

  TCP_ADDRESSINUSE = 6,
  TCP_ADDRESSERROR = 7,

  TCP_PORT_UNREACHABLE = 8,
  TCP_PROTOCOL_UNREACHABLE = 9,
  TCP_HOST_UNREACHABLE = 10,
  TCP_NETWORK_UNREACHABLE = 11,
  TCP_MESSAGE_TOO_LONG = 12,
  TCP_TTL_EXCEEDED = 13,
  TCP_TIME_EXCEEDED = 14,

  TCP_WOULDBLOCK = 15,

  TCP_BUFFER_INVALID = 16,

  TCP_OPERATION_INVALID = 17,
  TCP_OPERATION_UNKNOWN = 18
};

enum TCPEndpointOperation {
  TCPEndpoint_Operation_Bind = 1,
  TCPEndpoint_Operation_Listen = 2,
  TCPEndpoint_Operation_Connect = 3,
  TCPEndpoint_Operation_Send = 4,
  TCPEndpoint_Operation_Receive = 5,
  TCPEndpoint_Operation_Close = 6,
  TCPEndpoint_Operation_SetBlockingMode = 7,
  TCPEndpoint_Operation_ReadyForRead = 8,
  TCPEndpoint_Operation_ReadyForWrite = 9,
  TCPEndpoint_Operation_BacklogListen = 10,
  TCPEndpoint_Operation_Accept = 11,
  TCPEndpoint_Operation_BacklogQueues = 12,
  TCPEndpoint_Operation_Address = 13
};

/* The messages' fields are set by the constructors' initialisers, not assigned (see
 * openr_host/ant_msg.h). */

OPENR_HOST_ENDPOINT_BASE_MSG(TCP);

/* How many connections a backlog listen may queue. */
OPENR_HOST_ENDPOINT_FIELD_MSG(TCPEndpointBaseMsg, TCPEndpointBacklogQueueMsg,
                              TCPEndpoint_Operation_BacklogQueues, int16, backlog);

struct TCPEndpointBindMsg : public TCPEndpointBaseMsg {
  IPAddress lAddress;
  Port lPort;

  TCPEndpointBindMsg() {}
  TCPEndpointBindMsg(antModuleRef& _module, IPAddress _lAddress, Port _lPort)
      : TCPEndpointBaseMsg(_module, TCPEndpoint_Operation_Bind), lAddress(_lAddress), lPort(_lPort) {}
};

namespace openr_host {
/* Listen, BacklogListen and Connect: both ends, and nothing else. */
template <TCPEndpointOperation kOperation>
struct TCPEndpointEndsMsg : public TCPEndpointBaseMsg, public EndpointEnds {
  TCPEndpointEndsMsg() {}
  TCPEndpointEndsMsg(antModuleRef& _module, IPAddress _lAddress, Port _lPort, IPAddress _fAddress,
                     Port _fPort)
      : TCPEndpointBaseMsg(_module, kOperation), EndpointEnds(_lAddress, _lPort, _fAddress, _fPort) {}
};
}  // namespace openr_host

/* Answered when a peer has connected. */
struct TCPEndpointListenMsg : public openr_host::TCPEndpointEndsMsg<TCPEndpoint_Operation_Listen> {
  TCPEndpointListenMsg() {}
  TCPEndpointListenMsg(antModuleRef& _module, IPAddress _lAddress = 0, Port _lPort = 0,
                       IPAddress _fAddress = 0, Port _fPort = 0)
      : TCPEndpointEndsMsg(_module, _lAddress, _lPort, _fAddress, _fPort) {}
};

/* Answered, like a listen, when a peer has connected; the answer's queue goes to accept. */
struct TCPEndpointBacklogListenMsg
    : public openr_host::TCPEndpointEndsMsg<TCPEndpoint_Operation_BacklogListen> {
  TCPEndpointBacklogListenMsg() {}
  TCPEndpointBacklogListenMsg(antModuleRef& _module, IPAddress _lAddress = 0, Port _lPort = 0,
                              IPAddress _fAddress = 0, Port _fPort = 0)
      : TCPEndpointEndsMsg(_module, _lAddress, _lPort, _fAddress, _fPort) {}
};

struct TCPEndpointSendMsg : public TCPEndpointBaseMsg {
  byte* buffer;
  int size;
  int16 queueNr;

  TCPEndpointSendMsg() {}
  TCPEndpointSendMsg(antModuleRef& _module, byte* _buffer, int _size, int16 _queueNr = 0)
      : TCPEndpointBaseMsg(_module, TCPEndpoint_Operation_Send),
        buffer(_buffer),
        size(_size),
        queueNr(_queueNr) {}
};

struct TCPEndpointAcceptMsg : public TCPEndpointBaseMsg, public openr_host::EndpointEnds {
  int16 queueNr;

  TCPEndpointAcceptMsg() {}
  TCPEndpointAcceptMsg(antModuleRef& _module) : TCPEndpointBaseMsg(_module, TCPEndpoint_Operation_Accept) {}
};

/* Answered with at least sizeMin and at most sizeMax bytes in buffer; the answer's
 * sizeMin is the number received. */
struct TCPEndpointReceiveMsg : public TCPEndpointBaseMsg {
  byte* buffer;
  int sizeMin;
  int sizeMax;
  int16 queueNr;

  TCPEndpointReceiveMsg() {}
  TCPEndpointReceiveMsg(antModuleRef& _module, byte* _buffer, int _sizeMin, int _sizeMax, int16 _queueNr = 0)
      : TCPEndpointBaseMsg(_module, TCPEndpoint_Operation_Receive),
        buffer(_buffer),
        sizeMin(_sizeMin),
        sizeMax(_sizeMax),
        queueNr(_queueNr) {}
};

struct TCPEndpointConnectMsg : public openr_host::TCPEndpointEndsMsg<TCPEndpoint_Operation_Connect> {
  TCPEndpointConnectMsg() {}
  TCPEndpointConnectMsg(antModuleRef& _module, IPAddress _lAddress, Port _lPort, IPAddress _fAddress,
                        Port _fPort)
      : TCPEndpointEndsMsg(_module, _lAddress, _lPort, _fAddress, _fPort) {}
};

struct TCPEndpointCloseMsg : public TCPEndpointBaseMsg {
  bool abort;
  bool linger;
  int lingerTime;
  int16 queueNr;

  TCPEndpointCloseMsg() {}
  TCPEndpointCloseMsg(antModuleRef& _module, bool _linger = false, int _lingerTime = 0, bool _abort = false,
                      int16 _queueNr = -100)
      : TCPEndpointBaseMsg(_module, TCPEndpoint_Operation_Close),
        abort(_abort),
        linger(_linger),
        lingerTime(_lingerTime),
        queueNr(_queueNr) {}
};

/* The three that name a queue and nothing else: whether to block, and whether a read or
 * a write would block now (the answer's ready). */
struct TCPEndpointSetBlockingModeMsg : public TCPEndpointBaseMsg {
  bool blocking;
  int16 queueNr;

  TCPEndpointSetBlockingModeMsg() {}
  TCPEndpointSetBlockingModeMsg(antModuleRef& _module, bool _blocking, int16 _queueNr = 0)
      : TCPEndpointBaseMsg(_module, TCPEndpoint_Operation_SetBlockingMode),
        blocking(_blocking),
        queueNr(_queueNr) {}
};

namespace openr_host {
/* ReadyForRead and ReadyForWrite, which differ only in their operation. */
template <TCPEndpointOperation kOperation>
struct TCPEndpointReadyMsg : public TCPEndpointBaseMsg {
  boolean ready;
  int16 queueNr;

  TCPEndpointReadyMsg() {}
  TCPEndpointReadyMsg(antModuleRef& _module, int16 _queueNr)
      : TCPEndpointBaseMsg(_module, kOperation), queueNr(_queueNr) {}
};
}  // namespace openr_host

struct TCPEndpointReadyForReadMsg
    : public openr_host::TCPEndpointReadyMsg<TCPEndpoint_Operation_ReadyForRead> {
  TCPEndpointReadyForReadMsg() {}
  TCPEndpointReadyForReadMsg(antModuleRef& _module, int16 _queueNr = 0)
      : TCPEndpointReadyMsg(_module, _queueNr) {}
};

struct TCPEndpointReadyForWriteMsg
    : public openr_host::TCPEndpointReadyMsg<TCPEndpoint_Operation_ReadyForWrite> {
  TCPEndpointReadyForWriteMsg() {}
  TCPEndpointReadyForWriteMsg(antModuleRef& _module, int16 _queueNr = 0)
      : TCPEndpointReadyMsg(_module, _queueNr) {}
};

/* Answered with both ends' addresses. */
struct TCPEndpointAddressMsg : public TCPEndpointBaseMsg, public openr_host::EndpointEnds {
  int16 queueNr;

  TCPEndpointAddressMsg() {}
  TCPEndpointAddressMsg(antModuleRef& _module, int16 _queueNr = 0)
      : TCPEndpointBaseMsg(_module, TCPEndpoint_Operation_Address), queueNr(_queueNr) {}
};

#endif
