/* klopfdog's host OPEN-R SDK: <EventID.h>, the identity of a pending time or reply
 * event (EventID_UNDEF when invalid). */
#ifndef _EventID_h_DEFINED
#define _EventID_h_DEFINED

#include <Types.h>

#define EventID_UNDEF 0x0

#ifdef __cplusplus

class EventID {
 private:
  longword value;

 public:
  EventID() : value(EventID_UNDEF) {}
  EventID(longword vl) : value(vl) {}

  bool IsValid() const;
  void MakeInvalid();

  bool operator==(const EventID& eID) const;
  bool operator!=(const EventID& eID) const;

  void SetValue(longword vl);
  longword GetValue();
};

inline bool EventID::IsValid() const { return value != EventID_UNDEF; }
inline void EventID::MakeInvalid() { value = EventID_UNDEF; }
inline bool EventID::operator==(const EventID& eID) const { return value == eID.value; }
inline bool EventID::operator!=(const EventID& eID) const { return value != eID.value; }
inline void EventID::SetValue(longword vl) { value = vl; }
inline longword EventID::GetValue() { return value; }

#else

typedef struct {
  longword value;
} EventID;

#endif

#endif
