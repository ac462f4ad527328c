/* klopfdog host OPEN-R: MemoryMapAgent, the shared memory regions this process has
 * attached, shared by all instances. */
#ifndef KLOPFDOG_OPENR_MEMORYMAPAGENT_H
#define KLOPFDOG_OPENR_MEMORYMAPAGENT_H

#include <Types.h>
#include <map>
using std::less;
using std::map;
#include <OPENR/OPENR.h>

class MemoryMapAgent {
 private:
  static int numOfInstance_;
  static map<MemoryRegionID, void*, less<MemoryRegionID> > baseAddrs_;

 public:
  MemoryMapAgent();
  ~MemoryMapAgent();

  /* The address region memID is attached at, attaching it if need be. */
  OStatus GetBaseAddress(MemoryRegionID, void**);
  OStatus Register(MemoryRegionID memID, void* baseAddr);
  OStatus DetachAll();
#ifdef DEBUG
  void Print();
#endif
};

#endif
