/* klopfdog's host OPEN-R SDK: <MCOOPError.h>, mCOOP's status codes (with the
 * mailer's and the loader's). */
#ifndef _MCOOPError_h_DEFINED
#define _MCOOPError_h_DEFINED

#include <DownloaderError.h>
#include <MailerError.h>
#include <SystemError.h>
#include <Types.h>

const sError sRBOXALREADYUSED = SystemErrorBase + 9;
const sError sRIDCANNOTBETREATED = SystemErrorBase + 10;

const sError sRBOXWASCLEANED = SystemErrorBase + 12;
const sError sREPLIERFAILED = SystemErrorBase + 13;
const sError sNOTENOUGHSIZEOFMSG = SystemErrorBase + 14;

const sError sTIMEOUT = SystemErrorBase + 18;
const sError sMAILERNOTFOUND = SystemErrorBase + 19;

const sError sALREADYATTACHEDSHAREDMEM = SystemErrorBase + 31;
const sError sINVALIDSHAREDMEMID = SystemErrorBase + 32;
const sError sINVALIDSHAREDMEMPROTECT = SystemErrorBase + 33;
const sError sPERMISSIONDENIEDSHAREDMEM = SystemErrorBase + 34;

/* The same number as mDrive's. */
const sError sNOTIMERAVAILABLE = SystemErrorBase + 70;

/* Other names for the same codes. */
const sError sRBOXCANNOTBECREATED = sTIDCANNOTBECREATED;
const sError sINVALIDRID = sINVALIDTID;
const sError sRIDNOTFOUND = sTIDNOTFOUND;

const sError sINVALIDREPLY = sRBOXALREADYUSED;
const sError sFULLMSGQENT = sFULLMSGQENTRY;
const sError sFULLTEVENTMSGPOOL = sFULLEVENTENTRY;
const sError sFULLREVENTENT = sFULLEVENTENTRY;

const sError sSHMALREADYATTACHED = sALREADYATTACHEDSHAREDMEM;
const sError sSHMINVALIDBLOCKID = sINVALIDSHAREDMEMID;
const sError sSHMINVALIDPROTECT = sINVALIDSHAREDMEMPROTECT;
const sError sSHMPERMISSIONDENIED = sPERMISSIONDENIEDSHAREDMEM;

#endif
