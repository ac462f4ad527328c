/* klopfdog host OPEN-R: OShmPtrBase, a smart pointer to an RCRegion that holds one
 * reference on it (the older way to send data; see OShmPtr). */
#ifndef KLOPFDOG_OPENR_OSHMPTRBASE_H
#define KLOPFDOG_OPENR_OSHMPTRBASE_H

#include "RCRegion.h"

class OShmPtrBase {
 public:
  OShmPtrBase();
  OShmPtrBase(const OShmPtrBase& rhs);
  explicit OShmPtrBase(RCRegion* p);
  virtual ~OShmPtrBase();

  /* Drops the reference. */
  void Deallocate();
  const OShmPtrBase& operator=(const OShmPtrBase& rhs);
  char* BaseAddress() const { return (pointee_ ? pointee_->Base() : static_cast<char*>(NULL)); }
  size_t Size() const { return (pointee_ ? pointee_->Size() : 0); }

 protected:
  void init();
  RCRegion* pointee_;

 public:
  char* Base() const { return BaseAddress(); }
  RCRegion* RCRPtr() const { return pointee_; }
  MemoryRegionID MemID() const { return pointee_->MemID(); }
  unsigned int Offset() const { return pointee_->Offset(); }
};

/* Copies from the region s2 points at. */
void memcpy(void* s1, const OShmPtrBase& s2, size_t);

#endif
