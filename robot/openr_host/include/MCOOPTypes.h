/* klopfdog's host OPEN-R SDK: <MCOOPTypes.h>. */
#ifndef _MCOOPTypes_h_DEFINED
#define _MCOOPTypes_h_DEFINED

#include <TID.h>

/* A reply box: where the answer to a Send arrives. */
typedef TID RID;

#endif
