/* klopfdog's host OPEN-R SDK: <TID.h>, a transaction's identity: the mailer that
 * carries it and a number (TID_UNDEF when invalid). */
#ifndef _TID_h_DEFINED
#define _TID_h_DEFINED

#include <OID.h>
#include <Types.h>

#define TID_UNDEF 0

#ifdef __cplusplus

struct BaseTID {
  structOID mailer;
  longword value;
};

class TID {
 protected:
  OID mailer;
  longword value;

  TID(OID mlr, longword vl) : mailer(mlr), value(vl) {}
  TID(OID mlr);

  void SetMailer(OID mailer);
  void SetValue(longword value);

 public:
  TID();

  bool IsValid() const;
  void MakeInvalid();
  OID GetMailer();
  longword GetValue();

  bool operator==(const TID& tid) const;
  bool operator!=(const TID& tid) const;
};

inline TID::TID() : value(TID_UNDEF) { mailer.MakeInvalid(); }
inline TID::TID(OID mlr) : mailer(mlr), value(TID_UNDEF) {}
inline bool TID::IsValid() const { return value != TID_UNDEF; }
inline void TID::MakeInvalid() {
  mailer.MakeInvalid();
  value = TID_UNDEF;
}
inline void TID::SetMailer(OID mlr) { mailer = mlr; }
inline OID TID::GetMailer() { return mailer; }
inline void TID::SetValue(longword vl) { value = vl; }
inline longword TID::GetValue() { return value; }
inline bool TID::operator==(const TID& tid) const { return value == tid.value && mailer == tid.mailer; }
inline bool TID::operator!=(const TID& tid) const { return value != tid.value || mailer != tid.mailer; }

#else

typedef struct BaseTID {
  structOID mailer;
  longword value;
} BaseTID;
typedef BaseTID TID;

#endif

#endif
