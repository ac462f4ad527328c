/* klopfdog's host OPEN-R SDK: <antSharedBufferDef.h>, memory shared between a
 * program and the ANT stack (the data of sends and receives). The stack creates
 * it (antEnvCreateSharedBufferMsg); the program maps it before use. */
#ifndef _antSharedBufferDef_H_
#define _antSharedBufferDef_H_

#include <antTypes.h>

class antSharedBuffer {
  friend class antSharedBufferManager;

 public:
#ifdef ANT_INTERNAL
  /* The stack's own translation between its addresses and a program's. */
  static antError ExternalToInternal(antObjectID& _client, byte* _external, byte*& _internal, uint32 _size);
  static antError InternalToExternal(byte* _internal, byte*& _external, uint32 _size);
#else
  antError Map();   /* into the program's address space */
  antError UnMap(); /* out of it again */

  void* GetAddress(); /* where it is mapped */
  uint32 GetSize();
#endif

 private:
  MemoryRegionID region;
  void* base; /* the program's address of the buffer */
  uint32 size;
  void* cookie;
};

#ifndef ANT_INTERNAL
inline void* antSharedBuffer::GetAddress() { return base; }
inline uint32 antSharedBuffer::GetSize() { return size; }
#endif

#endif
