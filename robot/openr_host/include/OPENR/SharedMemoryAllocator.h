/* klopfdog host OPEN-R: SharedMemoryAllocator, the allocator of RCRegion's memory. */
#ifndef KLOPFDOG_OPENR_SHAREDMEMORYALLOCATOR_H
#define KLOPFDOG_OPENR_SHAREDMEMORYALLOCATOR_H

#include <OPENR/ShmUnitAllocator.h>

typedef ShmUnitAllocator SharedMemoryAllocator;

#endif
