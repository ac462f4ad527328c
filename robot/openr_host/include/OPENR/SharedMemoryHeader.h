/* klopfdog host OPEN-R: SharedMemoryHeader (ShmHdr), what the region allocators hand
 * out: a shared memory region, an offset into it and the size from there. 16 bytes
 * on the robot. */
#ifndef KLOPFDOG_OPENR_SHAREDMEMORYHEADER_H
#define KLOPFDOG_OPENR_SHAREDMEMORYHEADER_H

/* The robot's header relies on an earlier <iostream> for Print(); this one includes
 * it, so that it compiles alone. */
#include <iostream>
using std::cout;
using std::endl;
#include <MCOOP.h>
#include <OPENR/ODataFormats.h>

struct SharedMemoryHeader {
  MemoryRegionID memID;
  void* physAddr;
  size_t offset;
  size_t totalSize;

  /* Prints the four fields on standard output, one a line. */
  void Print() {
    cout << "memID     :" << (void*)(size_t)memID << endl;
    cout << "physAddr  :" << (void*)physAddr << endl;
    cout << "offset    :" << offset << endl;
    cout << "totalSize :" << totalSize << endl;
  }
};

typedef SharedMemoryHeader ShmHdr;

#endif
