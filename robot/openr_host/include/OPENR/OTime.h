/* klopfdog host OPEN-R: OTime, a calendar time (seconds since 1970, UTC) with the
 * robot's time-zone offset in hours. */
#ifndef KLOPFDOG_OPENR_OTIME_H
#define KLOPFDOG_OPENR_OTIME_H

#include <time.h>
#include <Types.h>
#include <OPENR/OStatus.h>

/* No time-zone offset set. */
const sbyte otimeTIME_DIF_UNDEF = 0x7F;
/* The robot's clock starts counting years here. */
const int otimeSTART_YEAR = 2000;

class OCalendarTime;

class OTime {
  friend class OCalendarTime;

 public:
  OTime();
  OTime(time_t clock, sbyte timeDif);
  OTime(const OTime& time);
  OTime& operator=(const OTime& time);

  bool operator<(const OTime& rhs) const;
  bool operator<=(const OTime& rhs) const;
  bool operator>(const OTime& rhs) const;
  bool operator>=(const OTime& rhs) const;
  bool operator==(const OTime& rhs) const;

  OStatus Set(time_t clock, sbyte timeDif);
  OStatus SetClock(time_t clock);
  OStatus SetLocalTime(time_t localTime);
  OStatus SetTimeDif(sbyte timeDif);

  time_t GetClock() const;
  time_t GetLocalTime() const;
  sbyte GetTimeDif() const;

 private:
  time_t clock_;
  sbyte timeDif_;
};

#endif
