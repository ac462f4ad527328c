/* Host stand-in for <OPENR/OPENR.h>: service entries and the lifecycle selectors. C++98. */
#ifndef KLOPFDOG_OPENR_HOST_OPENR_H
#define KLOPFDOG_OPENR_HOST_OPENR_H

#include <OID.h>
#include <Types.h>

const Selector oentryINIT = 0;
const Selector oentrySTART = 1;
const Selector oentrySTOP = 2;
const Selector oentryDESTROY = 3;
const Selector oentryBASE = 4;

struct OServiceEntry {
  OID oid;
  Selector selector;

  OServiceEntry() : selector(UNDEF) {}
  OServiceEntry(const OID& o, Selector s) : oid(o), selector(s) {}
  void Set(const OID& o, Selector s) {
    oid = o;
    selector = s;
  }
  OID GetOID() const { return oid; }
  Selector GetSelector() const { return selector; }
  bool IsValid() const { return oid.IsValid() && selector != UNDEF; }
  void MakeInvalid() {
    oid.MakeInvalid();
    selector = UNDEF;
  }
  bool operator==(const OServiceEntry& e) const { return oid == e.oid && selector == e.selector; }
  bool operator!=(const OServiceEntry& e) const { return !(*this == e); }
  bool operator<(const OServiceEntry& e) const {
    return oid < e.oid || (oid == e.oid && selector < e.selector);
  }
};

#endif
