/* klopfdog host OPEN-R: RCRegion, a reference-counted piece of shared memory, the
 * unit a subject sends its observers. It is made with one reference; removing the
 * last destroys it (and frees its memory if it allocated it), so it lives on the heap
 * only. */
#ifndef KLOPFDOG_OPENR_RCREGION_H
#define KLOPFDOG_OPENR_RCREGION_H

#include <iostream>
using std::cout;
using std::endl;
#include <OPENR/SharedMemoryHeader.h>
#include <OPENR/SharedMemoryAllocator.h>
#include <OPENR/StackAllocator.h>

typedef SharedMemoryAllocator SHMAllocator;
typedef unsigned int offset_t;

/* The object communication protocol versions this library speaks. */
#define OBJCOMM_VERSION_21
#define OBJCOMM_VERSION_22

class RCRegion {
 public:
  enum RegionType { SELF_ALLOCATED, REFERENCE_V20, REFERENCE_V10, UNDEF };

  /* No memory, no reference. */
  RCRegion();
  /* size bytes of its own; one reference. */
  explicit RCRegion(size_t size);
  /* Memory someone else allocated: offset bytes into region memID, at baseAddr if
   * known; one reference. */
  RCRegion(MemoryRegionID memID, offset_t offset, void* baseAddr = NULL, size_t size = 0);

  void AddReference();
  void RemoveReference();
  int NumberOfReference() const { return refCounter_; }

  char* Base() const;
  size_t Size() const;
  MemoryRegionID MemID() const;
  offset_t Offset() const;
  RegionType GetType() const;
  void SetSize(size_t size);

  /* Regions are made and destroyed often; their storage comes from a pool. */
  static void* operator new(size_t size);
  static void operator delete(void* ptr, size_t size);

 private:
  bool IsOwner() const;

  static SHMAllocator shm_allocator;

  /* Only RemoveReference destroys a region; it is not copied. */
  ~RCRegion();
  RCRegion(const RCRegion&);
  RCRegion& operator=(const RCRegion&);

  /* Constructors of older protocol versions, kept unavailable. */
  explicit RCRegion(ShmHdr* r);
  explicit RCRegion(void* baseAddr);
  ShmHdr* Region() const;
  ShmHdr* Header() const;

  /* Host internals: the host's region record. */
  int refCounter_;
  RegionType status_; /* SELF_ALLOCATED when baseAddr_ is its own */
  MemoryRegionID memID_;
  offset_t offset_;
  size_t size_;
  char* baseAddr_;

  friend class StackAllocator<RCRegion, 20>;
};

/* The older name. */
typedef RCRegion RCRegionBase;

#endif
