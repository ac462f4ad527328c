/* klopfdog's host OPEN-R SDK: <TimeEventInfo.h>, when a time event fires: after
 * relativeTime, then every periodicTime (0: once). */
#ifndef _TimeEventInfo_h_DEFINED
#define _TimeEventInfo_h_DEFINED

#include <Time_a.h>
#include <Types.h>

#ifdef __cplusplus

struct TimeEventInfo {
  typedef enum { Periodic, NonPeriodic } EventType;

  /* What happens to an event whose start has passed; the watchdog uses the same values. */
  typedef enum { ExceedStartImmediate = 0x00000000, ExceedStartError = 0x00010000 } EventAttr;

  RelativeTime relativeTime;
  RelativeTime periodicTime;
};

struct TimeEventInfoWithRelativeTime : public TimeEventInfo {
  bool isRelativeTime;
  EventType eventType;
  longword eventAttr;

  TimeEventInfoWithRelativeTime(RelativeTime, RelativeTime = 0,
                                longword eventAttr = TimeEventInfo::ExceedStartImmediate);
  void Set(RelativeTime, RelativeTime = 0, longword eventAttr = TimeEventInfo::ExceedStartImmediate);

  /* The older form: the type given, the period equal to the start (or none). */
  TimeEventInfoWithRelativeTime(EventType, RelativeTime);
  void Set(EventType, RelativeTime);
};

inline TimeEventInfoWithRelativeTime::TimeEventInfoWithRelativeTime(RelativeTime relTime,
                                                                    RelativeTime perTime, longword attr)
    : eventAttr(attr) {
  relativeTime = relTime;
  periodicTime = perTime;
  eventType = perTime == 0 ? TimeEventInfo::NonPeriodic : TimeEventInfo::Periodic;
  isRelativeTime = true;
}

inline void TimeEventInfoWithRelativeTime::Set(RelativeTime relTime, RelativeTime perTime, longword attr) {
  eventType = perTime == 0 ? TimeEventInfo::NonPeriodic : TimeEventInfo::Periodic;
  isRelativeTime = true;
  relativeTime = relTime;
  periodicTime = perTime;
  eventAttr = attr;
}

inline TimeEventInfoWithRelativeTime::TimeEventInfoWithRelativeTime(EventType eType, RelativeTime relTime) {
  Set(eType, relTime);
}

inline void TimeEventInfoWithRelativeTime::Set(EventType eType, RelativeTime relTime) {
  isRelativeTime = true;
  eventType = eType;
  eventAttr = TimeEventInfo::ExceedStartImmediate;
  relativeTime = relTime;
  periodicTime = eventType == TimeEventInfo::NonPeriodic ? RelativeTime(0) : relTime;
}

#else

typedef enum { Periodic, NonPeriodic } EventType;
typedef enum { ExceedStartImmediate = 0x00000000, ExceedStartError = 0x00010000 } EventAttr;

typedef struct TimeEventInfo {
  RelativeTime relativeTime;
  RelativeTime periodicTime;
} TimeEventInfo;

struct TimeEventInfoWithRelativeTime {
  struct TimeEventInfo timeEventInfo;
  bool isRelativeTime;
  EventType eventType;
  longword eventAttr;
};

#endif

#endif
