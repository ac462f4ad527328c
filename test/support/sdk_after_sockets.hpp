// Include after the system's socket headers (<netinet/in.h>) and before any header that
// brings in the OPEN-R SDK's <Internet.h>: both name the IP protocols, the SDK with plain
// macros of the same numbers, so the system's names are dropped and the SDK's take over.
// Only tests that hold both the PC's side and the dog's side in one program need it.
#undef IPPROTO_IP
#undef IPPROTO_ICMP
#undef IPPROTO_IGMP
#undef IPPROTO_GGP
#undef IPPROTO_TCP
#undef IPPROTO_EGP
#undef IPPROTO_PUP
#undef IPPROTO_UDP
#undef IPPROTO_IDP
#undef IPPROTO_TP
#undef IPPROTO_EON
#undef IPPROTO_ENCAP
#undef IPPROTO_RAW
#undef IPPROTO_MAX
