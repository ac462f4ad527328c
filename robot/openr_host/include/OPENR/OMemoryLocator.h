/* klopfdog host OPEN-R: OMemoryLocator, a place in shared memory: a region and an
 * offset into it. */
#ifndef KLOPFDOG_OPENR_OMEMORYLOCATOR_H
#define KLOPFDOG_OPENR_OMEMORYLOCATOR_H

#include <iostream>
using std::cout;
using std::endl;
using std::ostream;
#include <MCOOP.h>
#include <OID.h>

struct OMemoryLocator {
  MemoryRegionID mid;
  u_int offset;

  /* The invalid locator: both fields UNDEF. */
  OMemoryLocator() : mid(UNDEF), offset(UNDEF) {}
  OMemoryLocator(MemoryRegionID m, u_int o) : mid(m), offset(o) {}
  OMemoryLocator(const OMemoryLocator& e) : mid(e.mid), offset(e.offset) {}
  /* The implicit copy assignment, written out (see OServiceEntry in OPENR.h). */
  OMemoryLocator& operator=(const OMemoryLocator& e) {
    Set(e.mid, e.offset);
    return *this;
  }

  void Set(MemoryRegionID m, u_int o) {
    mid = m;
    offset = o;
  }
  bool IsInvalid() const { return (mid == UNDEF && offset == UNDEF); }
  void MakeInvalid() {
    mid = UNDEF;
    offset = UNDEF;
  }

  friend bool operator==(const OMemoryLocator& a, const OMemoryLocator& b) {
    return (a.mid == b.mid && a.offset == b.offset);
  }
  /* By region, then by offset. */
  friend bool operator<(const OMemoryLocator& a, const OMemoryLocator& b) {
    if (a.mid < b.mid) return true;
    if (a.mid == b.mid) return a.offset < b.offset;
    return false;
  }
};

/* Prints "mid = <region>, offset = <offset>", both in hex. */
inline ostream& operator<<(ostream& output, const OMemoryLocator& loc) {
  return output << "mid = " << (void*)(size_t)loc.mid << ", offset = " << (void*)(size_t)loc.offset;
}

#endif
