/* klopfdog's host OPEN-R SDK: <OPENR/OCalendarTime.h>, a date and time of day in the
 * robot's time zone, from and to an OTime or a clock (seconds since 1970, UTC) with the
 * time-zone offset in hours. The fields are public, as in the SDK. */
#ifndef _OCalendarTime_h_DEFINED
#define _OCalendarTime_h_DEFINED

#include <OPENR/OStatus.h>
#include <OPENR/OTime.h>

/* Days of the week (dow_). */
const int ocldtdowSUNDAY = 0;
const int ocldtdowMONDAY = 1;
const int ocldtdowTUESDAY = 2;
const int ocldtdowWEDNESDAY = 3;
const int ocldtdowTHURSDAY = 4;
const int ocldtdowFRIDAY = 5;
const int ocldtdowSATURDAY = 6;
/* 1 January of otimeSTART_YEAR (2000) was a Saturday. */
const int ocldtSTART_DAY_OF_THE_WEEK = ocldtdowSATURDAY;

class OCalendarTime {
 public:
  OCalendarTime();
  OCalendarTime(time_t clock, sbyte timeDif);
  OCalendarTime(const OTime& time);
  OCalendarTime(const OCalendarTime& calendarTime);
  OCalendarTime& operator=(const OCalendarTime& ocalendarTime);

  bool operator<(const OCalendarTime& rhs) const;
  bool operator<=(const OCalendarTime& rhs) const;
  bool operator>(const OCalendarTime& rhs) const;
  bool operator>=(const OCalendarTime& rhs) const;
  bool operator==(const OCalendarTime& rhs) const;

  OStatus SetTime(time_t clock, sbyte timeDif);
  OStatus SetTime(const OTime& time);
  OStatus GetTime(time_t* clock, sbyte* timeDif) const;
  OStatus GetTime(OTime* time) const;

  /* Every field in its range (the day within its month). */
  bool ProperDate() const;
  /* Sets dow_ from the date. */
  OStatus CorrectDayOfTheWeek();

  /* "2004/05/06 07:08:09 +9" (Print: to standard output, with a newline); RFC2822:
   * "Thu, 06 May 2004 07:08:09 +0900". str must hold 40 characters. */
  void Print() const;
  void Sprint(char* str) const;
  void RFC2822(char* str) const;

 public:
  int year_;      /* years since otimeSTART_YEAR */
  int month_;     /* 1..12 */
  int day_;       /* 1..31 */
  int hour_;      /* 0..23 */
  int min_;       /* 0..59 */
  int sec_;       /* 0..59 */
  int dow_;       /* day of the week, ocldtdowSUNDAY (0) .. ocldtdowSATURDAY (6) */
  sbyte timeDif_; /* time zone: hours from UTC, -12..12 */
};

/* A leap year of the Gregorian calendar (year as written, e.g. 2004). */
inline bool LeapYear(int year) {
  if (year % 400 == 0) return true;
  if (year % 100 == 0) return false;
  return year % 4 == 0;
}

#endif
