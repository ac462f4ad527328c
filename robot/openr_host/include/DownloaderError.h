/* klopfdog's host OPEN-R SDK: <DownloaderError.h>, the module loader's status codes. */
#ifndef _DownloaderError_h_DEFINED
#define _DownloaderError_h_DEFINED

#include <SystemError.h>
/* The SDK's header uses sError without including Types.h; this one stands alone. */
#include <Types.h>

const sError sNOMODULE = SystemErrorBase + 80;
const sError sBADFORMATMODULE = SystemErrorBase + 81;
const sError sBADCONFIGMODULE = SystemErrorBase + 82;
const sError sOBLETNOTFOUND = SystemErrorBase + 83;
const sError sOBLETNAMETOOLONG = SystemErrorBase + 84;

#endif
