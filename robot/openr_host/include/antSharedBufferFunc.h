/* klopfdog's host OPEN-R SDK: <antSharedBufferFunc.h>. In the SDK it holds, for the
 * stack's own build (ANT_INTERNAL), the inline address translations, which call
 * into <antSharedBufferManager.h>, a header the SDK does not ship. The host's
 * stack is not built from these headers, so here it declares nothing more. */
#ifndef _antSharedBufferFunc_H_
#define _antSharedBufferFunc_H_

#include <antTypes.h>

#endif
