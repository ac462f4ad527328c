/* klopfdog's host OPEN-R SDK: <MCOOP.h>, the mCOOP metaspace's calls: messages
 * between objects, events, memory, loading and naming. */
#ifndef _MCOOP_h_DEFINED
#define _MCOOP_h_DEFINED

#include <EventID.h>
#include <OID.h>
#include <SystemError.h>
#include <SystemResource.h>
#include <SystemTime.h>
#include <TID.h>
#include <TimeEventInfo.h>
#include <Types.h>
#include "MCOOPError.h"
#include "MCOOPTypes.h"

#ifdef __cplusplus
extern "C" {
#endif

sError Send(OID dest, Selector meth, void* msg, size_t sizeOfMsg);
sError SendWithRBox(OID dest, Selector meth, void* msg, size_t sizeOfMsg, RID* rBoxID);
#ifdef __cplusplus
sError Receive(RID rBoxID, void* msg = 0, size_t sizeOfMsg = 0, size_t* sizeOfReceivedMsg = NULL,
               RelativeTime* timeout = NULL);
sError Call(OID dest, Selector meth, void* msg, size_t sizeOfMsg, void* replyMsg = 0,
            size_t sizeOfReplyMsg = 0);
sError Reply(void* msg = 0, size_t sizeOfMsg = 0);
#else
sError Receive(RID rBoxID, void* msg, size_t sizeOfMsg, size_t* sizeOfReceivedMsg, RelativeTime* timeout);
sError Call(OID dest, Selector meth, void* msg, size_t sizeOfMsg, void* replyMsg, size_t sizeOfReplyMsg);
sError Reply(void* msg, size_t sizeOfMsg);
#endif
sError Delegate(OID dest, Selector meth, void* msg, size_t sizeOfMsg);
sError CleanRBox(RID rBoxID);
#ifdef __cplusplus
void Return(void* msg = 0, size_t sizeOfMsg = 0);
#else
void Return(void* msg, size_t sizeOfMsg);
#endif
void Exit();
void ExitFromPrologue();
sError GetSystemTime(SystemTime* sysTime);
sError SetReplyEvent(RID rBoxID, OID dest, Selector meth, void* msg, size_t sizeOfMsg, EventID* eventID);
sError SetTimeEvent(TimeEventInfo* info, OID dest, Selector meth, void* msg, size_t sizeOfMsg,
                    EventID* eventID);
sError CancelEvent(EventID eventID);
sError SetResourceValue(sResource res, slongword value);
#ifdef __cplusplus
sError GetResourceValue(sResource res, slongword* cur, slongword* max = NULL, slongword* min = NULL);
#else
sError GetResourceValue(sResource res, slongword* cur, slongword* max, slongword* min);
#endif
sError NewRegion(size_t size, void** pBaseAddress);
sError DeleteRegion(void* pBaseAddress);
sError New(OID cls, OID* instance);
sError Delete();
sError Load(char* moduleName, OID* instance);
sError LoadAndExecMAV(const char* pathName, longword arg1, longword arg2, longword priority, size_t stack,
                      size_t heap);
sError Unload(OID instance);
sError WhoAmI(OID* object);
sError Find(char*, OID* object);
sError FindSelector(char* name, Selector* meth);
sError Register(OID object, char* name);
sError Unregister(char* name);
sError SetEntryTable(size_t numberOfEntries, EntryTable*);
sError NewSharedMemoryRegion(size_t size, MemoryProtectionInfo info, MemoryRegionID* memRegionID,
                             void** baseAddr);
sError DeleteSharedMemoryRegion(MemoryRegionID memRegionID);
sError AllowToAttachMemoryRegion(MemoryRegionID memRegionID, MemoryProtectionInfo info, OID destObjID,
                                 bool givingOwnership);
sError AttachMemoryRegion(MemoryRegionID memRegionID, MemoryProtectionInfo info, void** baseAddr);
sError DetachMemoryRegion(MemoryRegionID memRegionID);
sError ChangeProtectionMemoryRegion(MemoryRegionID memRegionID, MemoryProtectionInfo info);
sError GrowMemoryRegion(MemoryRegionID memRegionID, size_t size);
sError ShrinkMemoryRegion(MemoryRegionID memRegionID, size_t size);
sError GetPageSize(size_t* size);
sError GetFreeMemorySize(size_t* size);

sError Wait(longword nanosec);

#ifdef __cplusplus
}
#endif

#ifdef __cplusplus
/* Other spellings of the calls above. */
inline sError Send(OID dest, Selector meth, void* msg, size_t sizeOfMsg, RID* rBoxID) {
  return SendWithRBox(dest, meth, msg, sizeOfMsg, rBoxID);
}

inline sError Find(char* name, Selector* meth) { return FindSelector(name, meth); }

inline sError Receive(RID rBoxID, void* msg, size_t sizeOfMsg, RelativeTime* timeout) {
  return Receive(rBoxID, msg, sizeOfMsg, NULL, timeout);
}
#endif

#endif
