/* klopfdog's host OPEN-R SDK: <OPENR/ODebug.h>, the SDK's printf-style debugging macros.
 * PRINTF always prints; ODEBUG, DPRINTF and DPRINTF2 do only when OPENR_DEBUG is defined
 * (and OPENR_NO_DEBUG is not). Each takes its printf arguments in parentheses of their
 * own: DPRINTF(("x %d\n", x)), DPRINTF2(condition, ("x %d\n", x)). */
#ifndef _ODebug_h_DEFINED
#define _ODebug_h_DEFINED

#include <stdio.h>

#ifdef OPENR_NO_DEBUG
#undef OPENR_DEBUG
#endif

#define PRINTF(args) (printf args)

#ifdef OPENR_DEBUG
#define ODEBUG(expression) (expression)
#define DPRINTF(args) (printf args)
#define DPRINTF2(condition, args) \
  {                               \
    if (condition) (printf args); \
  }
#else
#define ODEBUG(expression)
#define DPRINTF(args)
#define DPRINTF2(condition, args)
#endif

#endif
