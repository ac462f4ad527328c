/* klopfdog's host OPEN-R SDK: <ant.h> (MCOOP/), all of the ANT stack's interface
 * for an mCOOP object. */
#ifndef _ant_H_
#define _ant_H_

#include <antEnvMsg.h>
#include <antModuleRef.h>
#include <antSharedBuffer.h>
#include <antTypes.h>

#endif
