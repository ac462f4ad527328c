/* klopfdog's host OPEN-R SDK: <Internet.h>, IP protocol numbers and port ranges. */
#ifndef Internet_h_DEFINED
#define Internet_h_DEFINED

/* The SDK's header uses uint16 without including a header for it; this one stands alone. */
#include <Types.h>

#define IPPROTO_IP 0
#define IPPROTO_ICMP 1
#define IPPROTO_IGMP 2
#define IPPROTO_GGP 3
#define IPPROTO_TCP 6
#define IPPROTO_EGP 8
#define IPPROTO_PUP 12
#define IPPROTO_UDP 17
#define IPPROTO_IDP 22
#define IPPROTO_TP 29
#define IPPROTO_EON 80
#define IPPROTO_ENCAP 98
#define IPPROTO_RAW 255
#define IPPROTO_MAX 256

typedef uint16 Protocol;

/* Ports below IPPORT_RESERVED are privileged; above IPPORT_USERRESERVED, servers'. */
#define IPPORT_RESERVED 1024
#define IPPORT_USERRESERVED 5000

#endif
