/* klopfdog host OPEN-R: ShmUnitAllocator, cuts shared memory regions into pieces of
 * whole units (8-byte aligned) for RCRegion. */
#ifndef KLOPFDOG_OPENR_SHMUNITALLOCATOR_H
#define KLOPFDOG_OPENR_SHMUNITALLOCATOR_H

#include <list>
using std::list;
#include <OPENR/SharedMemoryHeader.h>
#include <OPENR/MemoryMapAgent.h>

class ShmUnitAllocator {
 public:
  ShmUnitAllocator();
  ~ShmUnitAllocator();

  ShmHdr* New(size_t size);
  void Delete(ShmHdr* region);

 private:
  /* size rounded up to 8 bytes, and above one unit to whole units. */
  size_t AlignQuantize(size_t size) {
    const size_t asize = ((size + 7) & 0xfffffff8);
    return (asize > UNIT_SIZE) ? ((asize - 1) / UNIT_SIZE + 1) * UNIT_SIZE : asize;
  }
  list<ShmHdr*>::iterator FindUsedRegion(size_t size);
  ShmHdr* AddBuffer(size_t size);
  size_t buffer_size() const { return 4096; }

  static const char* const libname;
  static const size_t UNIT_SIZE;

  list<ShmHdr*> regions_; /* pieces handed out and handed back */
  list<ShmHdr*> buffers_; /* the regions they are cut from */
  MemoryMapAgent memMapAgent_;
};

#endif
