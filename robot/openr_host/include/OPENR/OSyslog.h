/* klopfdog host OPEN-R: the system log. OSYSLOG1..4 log at a level chosen when the
 * program is built (OSYSLOG_SHOW, or SYSMSGSHOW); OSYSPRINT prints; OSYSDEBUG prints
 * only with OPENR_DEBUG. The doubled parentheses pass a whole printf argument list. */
#ifndef KLOPFDOG_OPENR_OSYSLOG_H
#define KLOPFDOG_OPENR_OSYSLOG_H

#include <Types.h>
#include <OPENR/OPENR.h>

/* How many OSYSLOGn levels are compiled in: 4 with SYSMSGSHOW > 0, else 1. */
#ifndef OSYSLOG_SHOW
#if SYSMSGSHOW > 0
#define OSYSLOG_SHOW 4
#else
#define OSYSLOG_SHOW 1
#endif
#endif

#if OSYSLOG_SHOW > 0
#define OSYSLOG1(x) (osyslog x)
#endif
#if OSYSLOG_SHOW > 1
#define OSYSLOG2(x) (osyslog x)
#endif
#if OSYSLOG_SHOW > 2
#define OSYSLOG3(x) (osyslog x)
#endif
#if OSYSLOG_SHOW > 3
#define OSYSLOG4(x) (osyslog x)
#endif

/* The levels not compiled in expand to nothing. */
#ifndef OSYSLOG1
#define OSYSLOG1(x)
#endif
#ifndef OSYSLOG2
#define OSYSLOG2(x)
#endif
#ifndef OSYSLOG3
#define OSYSLOG3(x)
#endif
#ifndef OSYSLOG4
#define OSYSLOG4(x)
#endif

#define OSYSPRINT(x) (osysprint x)

#ifdef OPENR_DEBUG
#define OSYSDEBUG(x) (osysprint x)
#else
#define OSYSDEBUG(x)
#endif

/* The longest message the log keeps. */
const size_t osyslogMAX_SIZE = 243;

typedef longword OSyslogPriority;
const OSyslogPriority osyslogERROR = 1;
const OSyslogPriority osyslogWARNING = 2;
const OSyslogPriority osyslogINFO = 3;
const OSyslogPriority osyslogDEBUG = 0xffffffff;
const OSyslogPriority osyslogDEBUG_NO_NEWLINE = 0xfffffffe;

OStatus osyslog(OSyslogPriority priority, const char* format, ...);
OStatus osysprint(const char* format, ...);

#endif
