/* klopfdog's host OPEN-R SDK: <SystemTime.h>, the kernel's clock: seconds and
 * microseconds (both all ones when invalid). */
#ifndef _SystemTime_h_DEFINED
#define _SystemTime_h_DEFINED

#include <Types.h>

struct structSystemTime {
  longword seconds;
  longword useconds;
};

#ifdef __cplusplus

struct SystemTime : structSystemTime {
  SystemTime() {
    seconds = 0;
    useconds = 0;
  }
  SystemTime(longword sec, longword usec) {
    seconds = sec;
    useconds = usec;
  }

  inline Boolean IsValid() { return !(seconds == 0xffffffff && useconds == 0xffffffff); }
  void MakeInvalid() {
    seconds = 0xffffffff;
    useconds = 0xffffffff;
  }
};

inline int operator<(const SystemTime& time1, const SystemTime& time2) {
  return time1.seconds < time2.seconds || (time1.seconds == time2.seconds && time1.useconds < time2.useconds);
}

inline SystemTime operator+(const SystemTime& time1, const SystemTime& time2) {
  SystemTime sum;
  sum.seconds = time1.seconds + time2.seconds;
  sum.useconds = time1.useconds + time2.useconds;
  if (sum.useconds >= 1000000) {
    ++sum.seconds;
    sum.useconds -= 1000000;
  }
  return sum;
}

/* time1 - time2, for time1 not before time2. */
inline SystemTime operator-(const SystemTime& time1, const SystemTime& time2) {
  SystemTime difference;
  difference.seconds = time1.seconds - time2.seconds;
  if (time1.useconds < time2.useconds) {
    difference.useconds = 1000000 + time1.useconds - time2.useconds;
    --difference.seconds;
  } else {
    difference.useconds = time1.useconds - time2.useconds;
  }
  return difference;
}

#else

typedef struct {
  longword seconds;
  longword useconds;
} SystemTime;

#endif

#endif
