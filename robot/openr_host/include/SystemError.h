/* klopfdog's host OPEN-R SDK: <SystemError.h>, the numbering of Aperios' status codes. */
#ifndef _SystemError_h_DEFINED
#define _SystemError_h_DEFINED

#define sSUCCESS 0

/* The virtual CPU's primitives fail with negative codes. */
#define VCPUErrorBase -1

#define mcCBIND (VCPUErrorBase - 0)
#define mcCTXTBUSY (VCPUErrorBase - 1)
#define mcCTXTSUSPEND (VCPUErrorBase - 2)
#define mcHARDMSG (VCPUErrorBase - 3)
#define mcINSTALLED (VCPUErrorBase - 4)
#define mcINVENTRY (VCPUErrorBase - 5)
#define mcINVMODE (VCPUErrorBase - 6)
#define mcINVSELECT (VCPUErrorBase - 7)
#define mcINVSTAT (VCPUErrorBase - 8)
#define mcINVTMP (VCPUErrorBase - 9)
#define mcMFAILED (VCPUErrorBase - 10)
#define mcNOBASE (VCPUErrorBase - 11)
#define mcNOMETA (VCPUErrorBase - 12)
#define mcNOTEMP (VCPUErrorBase - 13)
#define mcPRIMITIVE (VCPUErrorBase - 14)
#define mcRFAILED (VCPUErrorBase - 15)
#define errVCPUINVINST (VCPUErrorBase - 16)
#define errPLIBINVINDEX (VCPUErrorBase - 17)

#define sErrorBASE 0

/* Codes every object may return (0 is sSUCCESS). */
#define SystemCommonErrorBase (sErrorBASE + 0)
#define sUNDEF (SystemCommonErrorBase + 1)
#define sFAIL (SystemCommonErrorBase + 2)
#define sNOTSUPPORTED (SystemCommonErrorBase + 3)
#define sNOTENOUGHRES (SystemCommonErrorBase + 4)
#define sINVALIDARG (SystemCommonErrorBase + 5)
#define sNOMEMORY (SystemCommonErrorBase + 6)
#define sINVALIDOID (SystemCommonErrorBase + 7)
#define sNOTIMPLYET (SystemCommonErrorBase + 9)

/* Each metaspace numbers its own codes from here (10 to 399); MCOOPError.h for mCOOP. */
#define SystemErrorBase (sErrorBASE + 10)

/* API errors across metaspaces: the virtual CPU's (400 to 599), the global
 * libraries' (600 to 999). */
#define VCPUAPIErrorBase (sErrorBASE + 400)
#define GlobalLibAPIErrorBase (sErrorBASE + 600)

#define errVCPUTCSREENTER (VCPUAPIErrorBase + 0)
#define errVCPUTCSREEXIT (VCPUAPIErrorBase + 1)

#define GlobalLibErrorBase (sErrorBASE + 600)

#define SystemInternalErrorBase (sErrorBASE + 1000)
#define RTCDriverErrorBase (SystemInternalErrorBase + 20000)

/* Codes of single APIs, in their own headers. */
#define APISpecificErrorBase (sErrorBASE + 2000)

#endif
