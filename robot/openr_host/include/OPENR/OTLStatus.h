/* klopfdog's host OPEN-R SDK: <OPENR/OTLStatus.h>, what the SDK's template containers
 * (OList) answer. */
#ifndef _OTLStatus_h_DEFINED
#define _OTLStatus_h_DEFINED

typedef int OTLStatus;

const OTLStatus otlSUCCESS = 0;
const OTLStatus otlOVERFLOW = 1;  /* full: MaxSize items */
const OTLStatus otlUNDERFLOW = 2; /* empty */
const OTLStatus otlFAIL = 3;
const OTLStatus otlNOMEMORY = 4;

#endif
