/* klopfdog's host OPEN-R SDK: <MailerError.h>, the message mailer's status codes. */
#ifndef _MailerError_h_DEFINED
#define _MailerError_h_DEFINED

#include <SystemError.h>
#include <Types.h>

const sError sOBJNOTFOUND = SystemErrorBase + 2;
const sError sFULLMSGQENTRY = SystemErrorBase + 3;
const sError sFULLMSGPOOL = SystemErrorBase + 4;
const sError sEXCEEDEDSIZEOFMSG = SystemErrorBase + 5;
const sError sEXCEEDEDSIZEOFENTRYTABLE = SystemErrorBase + 6;
const sError sTIDCANNOTBECREATED = SystemErrorBase + 7;
const sError sINVALIDTID = SystemErrorBase + 8;

const sError sTIDNOTFOUND = SystemErrorBase + 11;

const sError sFULLEVENTENTRY = SystemErrorBase + 15;
const sError sINVALIDEVENTID = SystemErrorBase + 16;
const sError sINVALIDTEVENTINFO = SystemErrorBase + 17;

const sError sFAILINTERCOM = SystemErrorBase + 20;
const sError sINVALIDRESOURCE = SystemErrorBase + 21;

const sError sMailer_FullSystemTimerEntry = SystemErrorBase + 22;

#endif
