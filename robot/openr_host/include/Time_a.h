/* klopfdog's host OPEN-R SDK: <Time_a.h>, relative times (seconds and
 * milliseconds) and their conversion to and from the system clock. */
#ifndef _Time_a_h_DEFINED
#define _Time_a_h_DEFINED

#include <SystemTime.h>
#include <Types.h>

#ifdef __cplusplus

struct RelativeTime {
  longword sec;
  longword msec;

  RelativeTime() : sec(0), msec(0) {}
  RelativeTime(longword sc) : sec(sc), msec(0) {}
  RelativeTime(longword sc, longword msc) : sec(sc), msec(msc) {}
};

/* A calendar time. */
struct InternalTime {
  int day;      /* days since 1 January 1900 */
  longword sec; /* seconds since midnight, 0 to 86399 */
  int msec;     /* 0 to 999 */
};

inline int operator==(const RelativeTime& time1, const RelativeTime& time2) {
  return time1.sec == time2.sec && time1.msec == time2.msec;
}

RelativeTime ConvertToRelativeTime(const SystemTime& time);
SystemTime ConvertToSystemTime(const RelativeTime& time);

#else

typedef struct RelativeTime {
  longword sec;
  longword msec;
} RelativeTime;

#endif

#endif
