/* klopfdog host OPEN-R: the messages between objects and the system (object and
 * service managers, the virtual robot, the power manager), each a struct that
 * starts with its OMessageType. */
#ifndef KLOPFDOG_OPENR_OPENRMESSAGES_H
#define KLOPFDOG_OPENR_OPENRMESSAGES_H

#include <string.h>
#include <SystemError.h>
#include <OPENR/OPENR.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/OVRData.h>
#include <OPENR/OTime.h>
#include <OPENR/OPower.h>
#include <OPENR/OSyslog.h>
#include <OPENR/MWInformationTypes.h>

typedef longword OMessageType;

/* System messages start at 0, robot messages at 1024. */
const OMessageType OMessageSystemBase = 0;
const OMessageType OMessageRoboticBase = 1024;

const OMessageType omsgNULL = OMessageSystemBase + 0;
const OMessageType omsgSYS_ERROR = OMessageSystemBase + 1;
const OMessageType omsgOSTATUS = OMessageSystemBase + 2;
const OMessageType omsgREASON = OMessageSystemBase + 3;
const OMessageType omsgOID = OMessageSystemBase + 4;
const OMessageType omsgSYSOBJ_INFO = OMessageSystemBase + 5;
const OMessageType omsgCONNECT = OMessageSystemBase + 6;
const OMessageType omsgSERVICE_NAME = OMessageSystemBase + 7;
const OMessageType omsgSERVICE_ENTRY = OMessageSystemBase + 8;
const OMessageType omsgSERVICE_BINDING = OMessageSystemBase + 9;
const OMessageType omsgMEMORY_REGION_ID = OMessageSystemBase + 10;
const OMessageType omsgMWINFO_ID = OMessageSystemBase + 11;
const OMessageType omsgSYSLOG = OMessageSystemBase + 12;
const OMessageType omsgROBOT_DESIGN = OMessageSystemBase + 13;
const OMessageType omsgDESIGN_KEYWORD = OMessageSystemBase + 14;
const OMessageType omsgDESIGN_DATA = OMessageSystemBase + 15;
const OMessageType omsgFATAL = OMessageSystemBase + 16;
const OMessageType omsgMEMORY_STICK = OMessageSystemBase + 17;

const OMessageType omsgPRIMITIVE_LOCATOR = OMessageRoboticBase + 0;
const OMessageType omsgPRIMITIVE_ID = OMessageRoboticBase + 1;
const OMessageType omsgVR_DATA = OMessageRoboticBase + 2;
const OMessageType omsgVR_CONTROL = OMessageRoboticBase + 3;
const OMessageType omsgTIME = OMessageRoboticBase + 4;
const OMessageType omsgPOWER_MODE = OMessageRoboticBase + 5;
const OMessageType omsgPOWER_STATUS = OMessageRoboticBase + 6;
const OMessageType omsgMOTOR_POWER = OMessageRoboticBase + 7;
const OMessageType omsgPLUNGER = OMessageRoboticBase + 8;
const OMessageType omsgALARM = OMessageRoboticBase + 9;
const OMessageType omsgOBSERVE_POWER_STATUS = OMessageRoboticBase + 10;
const OMessageType omsgVOLUME = OMessageRoboticBase + 11;
const OMessageType omsgBMN_DATA_STREAM = OMessageRoboticBase + 12;
const OMessageType omsgSTATION_REGISTER = OMessageRoboticBase + 13;
const OMessageType omsgBOOT_CONDITION = OMessageRoboticBase + 14;
const OMessageType omsgBMN_MODE = OMessageRoboticBase + 15;
const OMessageType omsgBMN_SPECIAL_MODE = OMessageRoboticBase + 16;

/* The messages of one field besides msgType: the default constructor gives the field
 * `unset`, the other takes it. */
#define OPENR_HOST_VALUE_MESSAGE(Name, kType, Type, field, unset) \
  struct Name {                                                   \
    OMessageType msgType;                                         \
    Type field;                                                   \
                                                                  \
    Name() : msgType(kType), field(unset) {}                      \
    Name(Type _##field) : msgType(kType), field(_##field) {}      \
  }

/* The answers that carry an id and its status (memory regions, MW information). */
#define OPENR_HOST_ID_STATUS_MESSAGE(Name, kType, IdType, idField)         \
  struct Name {                                                            \
    OMessageType msgType;                                                  \
    IdType idField;                                                        \
    OStatus status;                                                        \
                                                                           \
    Name() : msgType(kType) {}                                             \
    Name(IdType id, OStatus s) : msgType(kType), idField(id), status(s) {} \
  }

/* ---- System messages ---- */

struct ONullMessage {
  OMessageType msgType;

  ONullMessage() : msgType(omsgNULL) {}
};

OPENR_HOST_VALUE_MESSAGE(OsErrorMessage, omsgSYS_ERROR, sError, error, sUNDEF);

OPENR_HOST_VALUE_MESSAGE(OStatusMessage, omsgOSTATUS, OStatus, status, oUNDEF);

/* A lifecycle call: the reason and up to oreasonPARAM_MAX_SIZE bytes of parameter. */
struct OReasonMessage {
  OMessageType msgType;
  OReason reason;
  size_t paramSize;
  byte param[oreasonPARAM_MAX_SIZE];

  OReasonMessage(OReason r) : msgType(omsgREASON), reason(r), paramSize(0) {}
  OReasonMessage(OReason r, const void* prm, size_t size) : msgType(omsgREASON), reason(r), paramSize(size) {
    memcpy(param, prm, size);
  }
};

OPENR_HOST_VALUE_MESSAGE(OOIDMessage, omsgOID, OID, oid, OID());

struct OSystemObjectInfoMessage {
  OMessageType msgType;
  OID oid;
  char name[oobjectNAME_MAX + 1];

  OSystemObjectInfoMessage(OID o, const char* n) : msgType(omsgSYSOBJ_INFO), oid(o) { strcpy(name, n); }
};

/* What the system sends an observer's Connect entry. */
struct OConnectMessage {
  OMessageType msgType;
  OConnectCmd command;
  OServiceEntry entry;
  char subName[oserviceNAME_MAX + 1];

  OConnectMessage() : msgType(omsgCONNECT) {}
  OConnectMessage(OConnectCmd c) : msgType(omsgCONNECT), command(c) {}
};

struct OServiceNameMessage {
  OMessageType msgType;
  char name[oserviceNAME_MAX + 1];
  OID oid; /* the object that asks, for checking */

  OServiceNameMessage() : msgType(omsgSERVICE_NAME) { name[0] = '\0'; }
  OServiceNameMessage(const char* n) : msgType(omsgSERVICE_NAME) { strcpy(name, n); }
  OServiceNameMessage(const char* n, const OID& o) : msgType(omsgSERVICE_NAME), oid(o) { strcpy(name, n); }
};

struct OServiceEntryMessage {
  OMessageType msgType;
  OServiceEntry entry;

  OServiceEntryMessage() : msgType(omsgSERVICE_ENTRY) {}
  OServiceEntryMessage(const OServiceEntry& e) : msgType(omsgSERVICE_ENTRY), entry(e) {}
  OServiceEntryMessage(OID o, Selector s) : msgType(omsgSERVICE_ENTRY), entry(o, s) {}
};

struct OServiceBindingMessage {
  OMessageType msgType;
  OServiceEntry entry;
  char name[oserviceNAME_MAX + 1];

  OServiceBindingMessage() : msgType(omsgSERVICE_BINDING) { name[0] = '\0'; }
  OServiceBindingMessage(const OServiceEntry& e, const char* n) : msgType(omsgSERVICE_BINDING), entry(e) {
    strcpy(name, n);
  }
};

OPENR_HOST_ID_STATUS_MESSAGE(OMemoryRegionIDMessage, omsgMEMORY_REGION_ID, MemoryRegionID, memID);

OPENR_HOST_ID_STATUS_MESSAGE(OMWInfoIDMessage, omsgMWINFO_ID, MWIID, mwiID);

struct OSyslogMessage {
  OMessageType msgType;
  OID oid;
  OSyslogPriority priority;
  char log[osyslogMAX_SIZE + 1];

  OSyslogMessage() : msgType(omsgSYSLOG), priority(osyslogWARNING) { log[0] = 0; }
};

struct ORobotDesignMessage {
  OMessageType msgType;
  char robotDesign[orobotdesignNAME_MAX + 1];
  OStatus status;

  ORobotDesignMessage() : msgType(omsgROBOT_DESIGN), status(oUNDEF) { robotDesign[0] = 0; }
  ORobotDesignMessage(char* n, OStatus st) : msgType(omsgROBOT_DESIGN), status(st) { strcpy(robotDesign, n); }
};

struct ODesignKeywordMessage {
  OMessageType msgType;
  char keyword[odesignkeywordNAME_MAX + 1];

  ODesignKeywordMessage() : msgType(omsgDESIGN_KEYWORD) { keyword[0] = 0; }
  ODesignKeywordMessage(const char* n) : msgType(omsgDESIGN_KEYWORD) { strcpy(keyword, n); }
};

struct ODesignDataMessage {
  OMessageType msgType;
  ODesignDataID dataID;
  size_t size;
  OStatus status;

  ODesignDataMessage() : msgType(omsgDESIGN_DATA) {}
  ODesignDataMessage(ODesignDataID id) : msgType(omsgDESIGN_DATA), dataID(id), size(0), status(oUNDEF) {}
  ODesignDataMessage(ODesignDataID id, size_t sz, OStatus st)
      : msgType(omsgDESIGN_DATA), dataID(id), size(sz), status(st) {}
};

OPENR_HOST_VALUE_MESSAGE(OFatalMessage, omsgFATAL, OFatal, fatal, ofatalUNDEF);

OPENR_HOST_VALUE_MESSAGE(OMemoryStickStatusMessage, omsgMEMORY_STICK, OMemoryStickStatus, status,
                         omemorystickUNDEF);

/* ---- Robot messages ---- */

struct OPrimitiveLocatorMessage {
  OMessageType msgType;
  char locator[ovrPATH_MAX + 1];

  OPrimitiveLocatorMessage(const char* l) : msgType(omsgPRIMITIVE_LOCATOR) { strcpy(locator, l); }
};

struct OPrimitiveIDMessage {
  OMessageType msgType;
  OStatus status;
  OPrimitiveID primitiveID;

  OPrimitiveIDMessage() : msgType(omsgPRIMITIVE_ID), status(oUNDEF), primitiveID(0) {}
  OPrimitiveIDMessage(OPrimitiveID prmID) : msgType(omsgPRIMITIVE_ID), status(oUNDEF), primitiveID(prmID) {}
  OPrimitiveIDMessage(OStatus st, OPrimitiveID prmID)
      : msgType(omsgPRIMITIVE_ID), status(st), primitiveID(prmID) {}
};

/* Up to ovrdataMAX_SIZE data vectors for the virtual robot. */
struct OVRDataMessage {
  OMessageType msgType;
  OServiceEntry entry;
  OAsyncReqID asyncReqID;
  size_t numData;
  OVRData data[ovrdataMAX_SIZE];

  OVRDataMessage() : msgType(omsgVR_DATA), entry(), asyncReqID(0), numData(0) {}
  OVRDataMessage(OVRData* dat, size_t nData, const OServiceEntry& e, OAsyncReqID reqID)
      : msgType(omsgVR_DATA), entry(e), asyncReqID(reqID) {
    numData = nData;
    for (size_t i = 0; i < numData; i++) data[i] = dat[i];
  }
};

/* A control request to the virtual robot with up to ovrctrlPARAM_MAX_SIZE bytes of
 * parameter. */
struct OVRControlMessage {
  OMessageType msgType;
  OStatus status;
  OVRRequest request;
  OServiceEntry entry;
  OAsyncReqID asyncReqID;
  size_t paramSize;
  longword padding;
  byte param[ovrctrlPARAM_MAX_SIZE];

  OVRControlMessage()
      : msgType(omsgVR_CONTROL), status(oUNDEF), request(ovrreqUNDEF), entry(), asyncReqID(0), paramSize(0) {}
  OVRControlMessage(OVRRequest req, void* prm, size_t size)
      : msgType(omsgVR_CONTROL), status(oUNDEF), request(req), entry(), asyncReqID(0), paramSize(size) {
    memcpy(param, prm, size);
  }
  OVRControlMessage(OVRRequest req, void* prm, size_t size, const OServiceEntry& e, OAsyncReqID reqID)
      : msgType(omsgVR_CONTROL), status(oUNDEF), request(req), entry(e), asyncReqID(reqID), paramSize(size) {
    memcpy(param, prm, size);
  }
  OVRControlMessage(OStatus st, OVRRequest req, void* prm, size_t size)
      : msgType(omsgVR_CONTROL), status(st), request(req), entry(), asyncReqID(0), paramSize(size) {
    memcpy(param, prm, size);
  }
  OVRControlMessage(OStatus st, OVRRequest req, void* prm, size_t size, OAsyncReqID reqID)
      : msgType(omsgVR_CONTROL), status(st), request(req), entry(), asyncReqID(reqID), paramSize(size) {
    memcpy(param, prm, size);
  }
};

struct OTimeMessage {
  OMessageType msgType;
  OTime time;

  OTimeMessage() : msgType(omsgTIME) {}
  OTimeMessage(const OTime& t) : msgType(omsgTIME), time(t) {}
  OTimeMessage(time_t gmt, sbyte timeDif) : msgType(omsgTIME), time(gmt, timeDif) {}
  OTimeMessage(time_t gmt) : msgType(omsgTIME), time(gmt, otimeTIME_DIF_UNDEF) {}
  OTimeMessage(sbyte timeDif) : msgType(omsgTIME), time(0, timeDif) {}
};

OPENR_HOST_VALUE_MESSAGE(OVolumeMessage, omsgVOLUME, byte, volume, 0);

struct OPowerStatusMessage {
  OMessageType msgType;
  OPowerStatus powerStatus;

  OPowerStatusMessage() : msgType(omsgPOWER_STATUS) {}
  OPowerStatusMessage(const OPowerStatus& status) : msgType(omsgPOWER_STATUS), powerStatus(status) {}
  OPowerStatusMessage(longword robotStatus, word batteryStatus, word remainingCapacity, word temperature,
                      word fullyChargedCapacity, word voltage, word current, sbyte timeDif, word volume)
      : msgType(omsgPOWER_STATUS),
        powerStatus(robotStatus, batteryStatus, remainingCapacity, temperature, fullyChargedCapacity, voltage,
                    current, timeDif, volume) {}
};

OPENR_HOST_VALUE_MESSAGE(OMotorPowerMessage, omsgMOTOR_POWER, bool, motorPower, false);

OPENR_HOST_VALUE_MESSAGE(OPlungerMessage, omsgPLUNGER, bool, plunger, false);

OPENR_HOST_VALUE_MESSAGE(OBmnModeMessage, omsgBMN_MODE, word, bmnMode, 0);

OPENR_HOST_VALUE_MESSAGE(OBmnSpecialModeMessage, omsgBMN_SPECIAL_MODE, byte, bmnSpecialMode, 0);

struct OBootConditionMessage {
  OMessageType msgType;
  OBootCondition bootCondition;

  OBootConditionMessage() : msgType(omsgBOOT_CONDITION) {}
  OBootConditionMessage(const OBootCondition& bootCondition)
      : msgType(omsgBOOT_CONDITION), bootCondition(bootCondition) {}
};

struct OAlarmMessage {
  OMessageType msgType;
  OTime alarmTime;
  OServiceEntry entry;

  OAlarmMessage() : msgType(omsgALARM) {}
  OAlarmMessage(const OServiceEntry& e) : msgType(omsgALARM), entry(e) {}
  OAlarmMessage(const OTime& time, const OServiceEntry& e) : msgType(omsgALARM), alarmTime(time), entry(e) {}
};

/* OPENR::ObservePowerStatus: the entry to call and the changes to call it for. */
struct OObservePowerStatusMessage {
  OMessageType msgType;
  OServiceEntry entry;
  OPowerStatus notifyStatus;

  OObservePowerStatusMessage() : msgType(omsgOBSERVE_POWER_STATUS) {}
  OObservePowerStatusMessage(const OServiceEntry& e) : msgType(omsgOBSERVE_POWER_STATUS), entry(e) {}
  OObservePowerStatusMessage(const OServiceEntry& e, const OPowerStatus& status)
      : msgType(omsgOBSERVE_POWER_STATUS), entry(e), notifyStatus(status) {}
};

struct OBmnDataStreamMessage {
  OMessageType msgType;
  byte dataType;
  MemoryRegionID memID;
  longword offset;
  longword length;
  OServiceEntry entry;

  OBmnDataStreamMessage() : msgType(omsgBMN_DATA_STREAM) {}
  OBmnDataStreamMessage(byte dt, MemoryRegionID mid, longword ofst, longword len, const OServiceEntry& e)
      : msgType(omsgBMN_DATA_STREAM), dataType(dt), memID(mid), offset(ofst), length(len), entry(e) {}
};

struct OStationRegisterMessage {
  OMessageType msgType;
  OStatus status;
  byte addr;
  longword data;

  OStationRegisterMessage() : msgType(omsgSTATION_REGISTER) {}
  OStationRegisterMessage(byte ad, longword dt) : msgType(omsgSTATION_REGISTER), addr(ad), data(dt) {}
  OStationRegisterMessage(byte ad) : msgType(omsgSTATION_REGISTER), addr(ad), data(0) {}
};

#undef OPENR_HOST_VALUE_MESSAGE
#undef OPENR_HOST_ID_STATUS_MESSAGE

#endif
