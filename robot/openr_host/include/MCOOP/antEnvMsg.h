/* klopfdog's host OPEN-R SDK: <antEnvMsg.h> (MCOOP/), the ANT messages for mCOOP
 * objects. The SDK's header also has a branch for Sony's non-gcc compiler
 * (Prologue and entry-table macros, from <InitInfo.h> and <EntryTable.h>, which
 * the SDK does not ship); gcc never takes it, and it is left out here. */
#ifndef _antEnvMsg_H_
#define _antEnvMsg_H_

#include <MCOOP.h>

#define ANTENVMSG void*

#include <antEnvInternalMsg.h>

#endif
