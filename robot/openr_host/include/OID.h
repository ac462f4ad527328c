/* klopfdog's host OPEN-R SDK: <OID.h>, an object's identity (an address).
 *
 * An invalid OID holds OID_UNDEF, all ones. On the robot that is the 32-bit
 * pointer 0xFFFFFFFF; on the host it is the all-ones pointer of the host's width
 * (OID_UNDEF sign-extended), so that no real address can be mistaken for it. */
#ifndef _OID_h_DEFINED
#define _OID_h_DEFINED

#include <Types.h>
#include <WellknownOID.h>

#define OID_UNDEF 0xFFFFFFFF

#ifdef __cplusplus
struct Object;

struct structOID {
  void* address;
};

class OID : public structOID {
 public:
  inline OID();
  inline OID(void* address);

  inline void SetAddress(void* value);
  inline void* GetAddress() const;
  inline bool IsValid() const;
  inline void MakeInvalid();

  inline bool operator==(const OID& oid) const;
  inline bool operator!=(const OID& oid) const;
  inline bool operator<(const OID& oid) const;
  inline bool operator<=(const OID& oid) const;
  inline bool operator>(const OID& oid) const;
  inline bool operator>=(const OID& oid) const;

  static OID Namer();
  static OID RegistryManager();

  inline Object* GetObject();
};

/* OID_UNDEF and OID_REGISTRYMGR become pointers by way of slongword and ptrdiff_t:
 * widened with their sign on the host, unchanged on the robot. */
inline OID::OID() { address = (void*)(ptrdiff_t)(slongword)OID_UNDEF; }
inline OID::OID(void* value) { address = value; }
inline void OID::SetAddress(void* value) { address = value; }
inline void* OID::GetAddress() const { return address; }
inline bool OID::IsValid() const { return address != (void*)(ptrdiff_t)(slongword)OID_UNDEF; }
inline void OID::MakeInvalid() { address = (void*)(ptrdiff_t)(slongword)OID_UNDEF; }

inline bool OID::operator==(const OID& oid) const { return address == oid.address; }
inline bool OID::operator!=(const OID& oid) const { return address != oid.address; }
inline bool OID::operator<(const OID& oid) const { return address < oid.address; }
inline bool OID::operator<=(const OID& oid) const { return address <= oid.address; }
inline bool OID::operator>(const OID& oid) const { return address > oid.address; }
inline bool OID::operator>=(const OID& oid) const { return address >= oid.address; }

inline OID OID::RegistryManager() { return OID((void*)(ptrdiff_t)(slongword)OID_REGISTRYMGR); }
inline Object* OID::GetObject() { return (Object*)address; }

#else

typedef struct structOID {
  void* address;
} structOID;
typedef structOID OID;

#endif

#endif
