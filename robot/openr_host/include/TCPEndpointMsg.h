/* Host stand-in for <TCPEndpointMsg.h>: the TCP endpoint operations the objects use
 * (listen, send, receive, close), backed by real sockets on the host. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_TCPENDPOINTMSG_H
#define KLOPFDOG_OPENR_HOST_TCPENDPOINTMSG_H

#include <IPAddress.h>
#include <antEnvMsg.h>

enum TCPEndpointError {
  TCP_SUCCESS = 0,
  TCP_FAIL = 1,
  TCP_CONNECTION_CLOSED = 2,
  TCP_CONNECTION_RESET = 3,
  TCP_CONNECTION_TIMEOUT = 4,
  TCP_CONNECTION_BUSY = 5,
  TCP_ADDRESSINUSE = 6,
  TCP_ADDRESSERROR = 7,
  TCP_WOULDBLOCK = 15,
  TCP_BUFFER_INVALID = 16,
  TCP_OPERATION_INVALID = 17,
  TCP_OPERATION_UNKNOWN = 18
};

enum TCPEndpointOperation {
  TCPEndpoint_Operation_Listen = 2,
  TCPEndpoint_Operation_Send = 4,
  TCPEndpoint_Operation_Receive = 5,
  TCPEndpoint_Operation_Close = 6
};

struct TCPEndpointBaseMsg : public antEnvMsg {
  TCPEndpointError error;
  TCPEndpointBaseMsg(antModuleRef& module, TCPEndpointOperation operation)
      : antEnvMsg(module, operation), error(TCP_FAIL) {}
};

struct TCPEndpointListenMsg : public TCPEndpointBaseMsg {
  IPAddress lAddress;
  Port lPort;
  IPAddress fAddress;
  Port fPort;
  TCPEndpointListenMsg(antModuleRef& module, IPAddress l = 0, Port lp = 0, IPAddress f = 0, Port fp = 0)
      : TCPEndpointBaseMsg(module, TCPEndpoint_Operation_Listen),
        lAddress(l),
        lPort(lp),
        fAddress(f),
        fPort(fp) {}
};

struct TCPEndpointSendMsg : public TCPEndpointBaseMsg {
  byte* buffer;
  int size;
  int16 queueNr;
  TCPEndpointSendMsg(antModuleRef& module, byte* b, int s, int16 q = 0)
      : TCPEndpointBaseMsg(module, TCPEndpoint_Operation_Send), buffer(b), size(s), queueNr(q) {}
};

/* After the reply, sizeMin holds the number of bytes received. */
struct TCPEndpointReceiveMsg : public TCPEndpointBaseMsg {
  byte* buffer;
  int sizeMin;
  int sizeMax;
  int16 queueNr;
  TCPEndpointReceiveMsg(antModuleRef& module, byte* b, int smin, int smax, int16 q = 0)
      : TCPEndpointBaseMsg(module, TCPEndpoint_Operation_Receive),
        buffer(b),
        sizeMin(smin),
        sizeMax(smax),
        queueNr(q) {}
};

struct TCPEndpointCloseMsg : public TCPEndpointBaseMsg {
  bool abort;
  bool linger;
  int lingerTime;
  int16 queueNr;
  TCPEndpointCloseMsg(antModuleRef& module, bool l = false, int lt = 0, bool a = false, int16 q = -100)
      : TCPEndpointBaseMsg(module, TCPEndpoint_Operation_Close),
        abort(a),
        linger(l),
        lingerTime(lt),
        queueNr(q) {}
};

#endif
