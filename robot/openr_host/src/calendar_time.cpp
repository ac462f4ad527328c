// OCalendarTime (OPENR/OCalendarTime.h): a broken-down date in the robot's time zone.
// The fields are the local time (UTC plus timeDif_ hours); years count from
// otimeSTART_YEAR. Comparisons compare the instants (UTC), not the fields.
#include <OPENR/OCalendarTime.h>

#include <cstdio>
#include <ctime>

namespace {

time_t zone_seconds(sbyte timeDif) {
  return timeDif == otimeTIME_DIF_UNDEF ? 0 : static_cast<time_t>(timeDif) * 3600;
}

bool valid_zone(sbyte timeDif) { return timeDif == otimeTIME_DIF_UNDEF || (timeDif >= -12 && timeDif <= 12); }

int days_in_month(int year, int month) {
  static const int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && LeapYear(year) ? 29 : days[month - 1];
}

// The instant of the fields, UTC; false if they are not a proper date.
bool instant(const OCalendarTime& t, time_t* clock) {
  if (!t.ProperDate()) return false;
  std::tm fields{};
  fields.tm_year = t.year_ + otimeSTART_YEAR - 1900;
  fields.tm_mon = t.month_ - 1;
  fields.tm_mday = t.day_;
  fields.tm_hour = t.hour_;
  fields.tm_min = t.min_;
  fields.tm_sec = t.sec_;
  *clock = timegm(&fields) - zone_seconds(t.timeDif_);
  return true;
}

time_t instant_or_zero(const OCalendarTime& t) {
  time_t clock = 0;
  return instant(t, &clock) ? clock : 0;
}

const char* const kDays[] = {"Sun", "Mon", "Tue", "Wed", "Thu", "Fri", "Sat"};
const char* const kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                               "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

}  // namespace

OCalendarTime::OCalendarTime()
    : year_(0),
      month_(1),
      day_(1),
      hour_(0),
      min_(0),
      sec_(0),
      dow_(ocldtSTART_DAY_OF_THE_WEEK),
      timeDif_(0) {}

OCalendarTime::OCalendarTime(time_t clock, sbyte timeDif) : OCalendarTime() { SetTime(clock, timeDif); }

OCalendarTime::OCalendarTime(const OTime& time) : OCalendarTime() { SetTime(time); }

OCalendarTime::OCalendarTime(const OCalendarTime& calendarTime) = default;
OCalendarTime& OCalendarTime::operator=(const OCalendarTime& ocalendarTime) = default;

bool OCalendarTime::operator<(const OCalendarTime& rhs) const {
  return instant_or_zero(*this) < instant_or_zero(rhs);
}
bool OCalendarTime::operator<=(const OCalendarTime& rhs) const {
  return instant_or_zero(*this) <= instant_or_zero(rhs);
}
bool OCalendarTime::operator>(const OCalendarTime& rhs) const { return rhs < *this; }
bool OCalendarTime::operator>=(const OCalendarTime& rhs) const { return rhs <= *this; }
bool OCalendarTime::operator==(const OCalendarTime& rhs) const {
  return instant_or_zero(*this) == instant_or_zero(rhs);
}

OStatus OCalendarTime::SetTime(time_t clock, sbyte timeDif) {
  if (!valid_zone(timeDif)) return oFAIL;
  const time_t local = clock + zone_seconds(timeDif);
  std::tm fields{};
  if (gmtime_r(&local, &fields) == nullptr || fields.tm_year + 1900 < otimeSTART_YEAR) return oFAIL;
  year_ = fields.tm_year + 1900 - otimeSTART_YEAR;
  month_ = fields.tm_mon + 1;
  day_ = fields.tm_mday;
  hour_ = fields.tm_hour;
  min_ = fields.tm_min;
  sec_ = fields.tm_sec;
  dow_ = fields.tm_wday;
  timeDif_ = timeDif == otimeTIME_DIF_UNDEF ? 0 : timeDif;
  return oSUCCESS;
}

OStatus OCalendarTime::SetTime(const OTime& time) { return SetTime(time.GetClock(), time.GetTimeDif()); }

OStatus OCalendarTime::GetTime(time_t* clock, sbyte* timeDif) const {
  time_t at = 0;
  if (clock == nullptr || timeDif == nullptr || !instant(*this, &at)) return oFAIL;
  *clock = at;
  *timeDif = timeDif_;
  return oSUCCESS;
}

OStatus OCalendarTime::GetTime(OTime* time) const {
  time_t at = 0;
  if (time == nullptr || !instant(*this, &at)) return oFAIL;
  return time->Set(at, timeDif_);
}

bool OCalendarTime::ProperDate() const {
  if (year_ < 0 || month_ < 1 || month_ > 12 || day_ < 1) return false;
  if (day_ > days_in_month(year_ + otimeSTART_YEAR, month_)) return false;
  if (hour_ < 0 || hour_ > 23 || min_ < 0 || min_ > 59 || sec_ < 0 || sec_ > 59) return false;
  return dow_ >= ocldtdowSUNDAY && dow_ <= ocldtdowSATURDAY && valid_zone(timeDif_);
}

OStatus OCalendarTime::CorrectDayOfTheWeek() {
  if (year_ < 0 || month_ < 1 || month_ > 12 || day_ < 1 ||
      day_ > days_in_month(year_ + otimeSTART_YEAR, month_))
    return oFAIL;
  long days = 0;  // since 1 January of otimeSTART_YEAR
  for (int y = otimeSTART_YEAR; y < year_ + otimeSTART_YEAR; ++y) days += LeapYear(y) ? 366 : 365;
  for (int m = 1; m < month_; ++m) days += days_in_month(year_ + otimeSTART_YEAR, m);
  days += day_ - 1;
  dow_ = static_cast<int>((ocldtSTART_DAY_OF_THE_WEEK + days) % 7);
  return oSUCCESS;
}

void OCalendarTime::Print() const {
  char text[40];
  Sprint(text);
  std::printf("%s\n", text);
}

void OCalendarTime::Sprint(char* str) const {
  std::snprintf(str, 40, "%04d/%02d/%02d %02d:%02d:%02d %+d", year_ + otimeSTART_YEAR, month_, day_, hour_,
                min_, sec_, static_cast<int>(timeDif_));
}

void OCalendarTime::RFC2822(char* str) const {
  const int dow = dow_ >= 0 && dow_ <= 6 ? dow_ : 0;
  const int month = month_ >= 1 && month_ <= 12 ? month_ : 1;
  const int zone = static_cast<int>(timeDif_);
  std::snprintf(str, 40, "%s, %02d %s %04d %02d:%02d:%02d %c%02d00", kDays[dow], day_, kMonths[month - 1],
                year_ + otimeSTART_YEAR, hour_, min_, sec_, zone < 0 ? '-' : '+', zone < 0 ? -zone : zone);
}
