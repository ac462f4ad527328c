/* klopfdog's host OPEN-R SDK: <EndpointTypes.h>, the kinds of endpoint the ANT
 * network stack creates (antEnvCreateEndpointMsg's protocol). */
#ifndef _EndpointTypes_H_
#define _EndpointTypes_H_

enum {
  EndpointType_TCP = 1,
  EndpointType_UDP = 2,
  EndpointType_TFTP = 3,
  EndpointType_DNS = 4,
  EndpointType_POP3 = 5,
  EndpointType_SMTP = 6,
  EndpointType_IP = 7,
  EndpointType_MIBII = 8,
  EndpointType_MIB_ETHERNET = 9
};

#endif
