/* klopfdog's host OPEN-R SDK: <WellknownOID.h>, the OIDs every object knows. */
#ifndef WellknownOID_h_DEFINED
#define WellknownOID_h_DEFINED

#include <FixedPtr.h>

#define OID_ALL 0x00000000

#define WELKNOWNOID_NUM 1
#define OID_REGISTRYMGR 0x80000000

#endif
