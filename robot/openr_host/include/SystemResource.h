/* klopfdog's host OPEN-R SDK: <SystemResource.h>, the resources an object may ask
 * the kernel about (GetResourceValue). */
#ifndef _SystemResource_h_DEFINED
#define _SystemResource_h_DEFINED

#include <Types.h>

typedef longword sResource;

const longword SystemCommonResourceBase = 0;
const sResource rUNDEF = SystemCommonResourceBase + 0;

/* Each metaspace numbers its own resources from here. */
const longword SystemResourceBase = 10;

/* mCOOP's and mDrive's. */
const sResource rMAXMESSAGESIZE = SystemResourceBase + 0;
const sResource rMAXQUEUESIZE = SystemResourceBase + 1;
const sResource rMAXEVENT = SystemResourceBase + 2;
const sResource rMAXENTRIES = SystemResourceBase + 3;

/* mDrive's. */
const sResource rMAXSWITCHNUMOFS = SystemResourceBase + 4;
#define rMAXSWITCHNUM(x) (rMAXSWITCHNUMOFS + x)

const longword NumberOfResource = SystemResourceBase + 4 + 256;

#endif
