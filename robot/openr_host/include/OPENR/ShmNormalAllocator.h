/* klopfdog host OPEN-R: ShmNormalAllocator, hands out pieces of shared memory regions
 * of the size asked for (the other allocator, ShmUnitAllocator, is the one in use). */
#ifndef KLOPFDOG_OPENR_SHMNORMALALLOCATOR_H
#define KLOPFDOG_OPENR_SHMNORMALALLOCATOR_H

#include <list>
using std::list;
#include <OPENR/SharedMemoryHeader.h>

class ShmNormalAllocator {
 public:
  ShmNormalAllocator();
  ~ShmNormalAllocator();

  ShmHdr* New(size_t size);
  void Delete(ShmHdr* region);

 private:
  list<ShmHdr*>::iterator FindUsedRegion(size_t size);
  ShmHdr* AddBuffer(size_t size);
  size_t buffer_size() const { return 4096; }

  static const char* const libname;

  list<ShmHdr*> regions_;
  list<ShmHdr*> buffers_;
};

#endif
