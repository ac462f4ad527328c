/* klopfdog host OPEN-R: the basic OPEN-R types and constants: lifecycle selectors,
 * the reasons an object starts and stops, service entries, primitive, sensor and
 * device kinds, and the ids the OPENR:: calls hand out. */
#ifndef KLOPFDOG_OPENR_OPENR_H
#define KLOPFDOG_OPENR_OPENR_H

#include <string.h>
#include <OID.h>
#include <Types.h>
#include <OPENR/OStatus.h>

/* The selectors of an object's lifecycle entries; the stub's own entries follow. */
const Selector oentryINIT = 0;
const Selector oentrySTART = 1;
const Selector oentrySTOP = 2;
const Selector oentryDESTROY = 3;
const Selector oentryBASE = 4;

/* Why the system calls an object's lifecycle entry. */
typedef longword OReason;
const OReason oreasonUNDEF = 0xffffffff;
const OReason oreasonBOOT = 0;
const OReason oreasonSHUTDOWN = 1;

/* The memory stick at boot. */
typedef longword OMemoryStickStatus;
const OMemoryStickStatus omemorystickUNDEF = 0xffffffff;
const OMemoryStickStatus omemorystickNOT_EXIST = 0;
const OMemoryStickStatus omemorystickWRITE_PROTECTED = 1;
const OMemoryStickStatus omemorystickWRITABLE = 2;

/* What a boot event carries. */
struct OBootParam {
  OMemoryStickStatus memoryStickStatus;

  OBootParam() : memoryStickStatus(omemorystickUNDEF) {}
  OBootParam(OMemoryStickStatus st) : memoryStickStatus(st) {}
};

/* What a shutdown event carries. */
struct OShutdownParam {
  bool batteryEnough;

  OShutdownParam() : batteryEnough(false) {}
  OShutdownParam(bool enough) : batteryEnough(enough) {}
};

/* The most bytes an event's parameter holds. */
const int oreasonPARAM_MAX_SIZE = 128;

/* The fatal errors an object may report with OPENR::Fatal. */
typedef longword OFatal;
const OFatal ofatalUNDEF = 0xffffffff;
const OFatal ofatalMEMORY_STICK = 0;
const OFatal ofatalPAUSE_SW = 1;
const OFatal ofatalORB = 2;

/* What a connect message asks an observer to do. */
typedef longword OConnectCmd;
const OConnectCmd oconnectcmdCONNECT = 0;
const OConnectCmd oconnectcmdDISCONNECT = 1;
const OConnectCmd oconnectcmdDISCONNECTALL = 2;

/* An entry of an object: its OID and the selector of one of its methods. */
struct OServiceEntry {
  OID oid;
  Selector selector;

  OServiceEntry() : selector(UNDEF) { oid.MakeInvalid(); }
  OServiceEntry(OID o, Selector s) : oid(o), selector(s) {}
  OServiceEntry(const OServiceEntry& e) : oid(e.oid), selector(e.selector) {}
  /* The copy assignment the compiler declares anyway, written out so that C++11 and
   * later do not warn of an implicit one beside a user-declared copy constructor. */
  OServiceEntry& operator=(const OServiceEntry& e) {
    Set(e.oid, e.selector);
    return *this;
  }

  void Set(OID o, Selector s) { oid = o, selector = s; }
  OID GetOID() const { return oid; }
  Selector GetSelector() const { return selector; }
  bool IsValid() const { return (oid.IsValid() == true && selector != UNDEF) ? true : false; }
  void MakeInvalid() {
    oid.MakeInvalid();
    selector = UNDEF;
  }

  friend bool operator==(const OServiceEntry& a, const OServiceEntry& b) {
    return (a.oid == b.oid && a.selector == b.selector);
  }
  friend bool operator!=(const OServiceEntry& a, const OServiceEntry& b) {
    return !(a.oid == b.oid && a.selector == b.selector);
  }
  /* By OID, then by selector. */
  friend bool operator<(const OServiceEntry& a, const OServiceEntry& b) {
    if (a.oid < b.oid) return true;
    if (a.oid == b.oid) return a.selector < b.selector;
    return false;
  }
};

/* The longest names (not counting the terminating NUL). */
const int oserviceNAME_MAX = 127;
const int oobjectNAME_MAX = 63;
const int ovrNAME_MAX = 31;
const int ovrPATH_MAX = 127;
const int orobotdesignNAME_MAX = 31;
const int odesignkeywordNAME_MAX = 127;

/* The design data keyword of the CPU's description. */
#define odesignkeywordCPUINFO "SYS_CPUINFO"

/* The CPU's description, 256 bytes. */
struct OCPUInfo {
  longword sclk;        /* system clock, Hz */
  longword pclk;        /* pipeline clock, Hz */
  longword processorID; /* the processor's id */
  byte reserved[244];
};

/* Frame numbers: the largest, and the one that marks none. */
const longword oframeMAX_NUMBER = 0x0ffffff0;
const longword oframeINVALID_NUMBER = 0xffffffff;

/* The robot's devices. */
typedef longword ODeviceID;
typedef longword ODeviceType;
const ODeviceType odevtypeUNDEF = 0;
const ODeviceType odevtypeHUB = 1;
const ODeviceType odevtypeSERVO = 2;
const ODeviceType odevtypeAUDIO = 3;
const ODeviceType odevtypeFBK = 4;
#define odevtypeSERVO_NAME "Servo"
#define odevtypeAUDIO_NAME "Audio"
#define odevtypeFBK_NAME "Fbk"

/* A primitive (one joint, sensor, LED, ...) opened by OPENR::OpenPrimitive. */
typedef longword OPrimitiveID;
const OPrimitiveID oprimitiveID_UNDEF = 0xffffffff;

/* The kinds of primitive, and the names their locators carry. */
typedef longword OPrimitiveType;
const OPrimitiveType oprimitiveUNDEF = 0;
const OPrimitiveType oprimitiveCOORDINATE = 1;
const OPrimitiveType oprimitiveRECEPTOR = 2;
const OPrimitiveType oprimitivePLUG = 3;
const OPrimitiveType oprimitiveLINK = 4;
const OPrimitiveType oprimitiveJOINT = 5;
const OPrimitiveType oprimitiveSENSOR = 6;
const OPrimitiveType oprimitiveSPEAKER = 7;
const OPrimitiveType oprimitiveMIC = 8;
const OPrimitiveType oprimitiveFBKIMAGESENSOR = 9;
const OPrimitiveType oprimitiveLED = 10;
const OPrimitiveType oprimitiveJOINT2 = 11;
const OPrimitiveType oprimitiveLED2 = 12;
const OPrimitiveType oprimitiveJOINT3 = 13;
const OPrimitiveType oprimitiveJOINT4 = 14;
const OPrimitiveType oprimitiveBLUETOOTH = 15;
const OPrimitiveType oprimitiveLED3 = 16;
#define oprimitiveCOORDINATE_NAME "Coordinate"
#define oprimitiveRECEPTOR_NAME "Receptor"
#define oprimitivePLUG_NAME "Plug"
#define oprimitiveLINK_NAME "Link"
#define oprimitiveJOINT_NAME "Joint"
#define oprimitiveJOINT2_NAME "Joint2"
#define oprimitiveJOINT3_NAME "Joint3"
#define oprimitiveJOINT4_NAME "Joint4"
#define oprimitiveSENSOR_NAME "Sensor"
#define oprimitiveSPEAKER_NAME "Speaker"
#define oprimitiveMIC_NAME "Mic"
#define oprimitiveFBKIMAGESENSOR_NAME "FbkImageSensor"
#define oprimitiveLED_NAME "LED"
#define oprimitiveLED2_NAME "LED2"
#define oprimitiveLED3_NAME "LED3"
#define oprimitiveBLUETOOTH_NAME "Bluetooth"

/* A CPC (configurable physical component) model. */
typedef longword OCPCModelID;
const OCPCModelID ocpcmodelID_UNDEF = 0xffffffff;

/* The kinds of sensor primitive. */
typedef longword OSensorType;
const OSensorType osensorUNDEF = 0;
const OSensorType osensorSWITCH = 1;
const OSensorType osensorACCELEROMETER = 2;
const OSensorType osensorGYROMETER = 3;
const OSensorType osensorTACTILE_SENSOR = 4;
const OSensorType osensorTHERMOMETER = 5;
const OSensorType osensorPSD = 6;
const OSensorType osensorROTARY_SENSOR = 7;
const OSensorType osensorBT_SWITCH = 8;
const OSensorType osensorRAW_SENSOR = 9;
const OSensorType osensorTM_SENSOR = 10;

/* Asynchronous requests to the virtual robot. */
const size_t oasyncReqID_MAX_SIZE = 32;
typedef longword OAsyncReqID;
const OAsyncReqID oasyncReqID_UNDEF = 0xffffffff;

/* Sync keys, which make command vectors start together. */
const size_t ovrsynckeyMAX_SIZE = 8; /* the older name of ovrsynckeyMAX_NUM_KEY */
const size_t ovrsynckeyMAX_NUM_KEY = 8;
const size_t ovrsynckeyMAX_NUM_DIVISION = 16;
typedef longword OVRSyncKey;
const OVRSyncKey ovrsynckeyUNDEF = 0xffffffff;

/* Control requests to the virtual robot and to primitives. */
const size_t ovrctrlPARAM_MAX_SIZE = 192;
const size_t ovrctrlDEVICE_MAX = 32;
typedef longword OVRRequest;
const OVRRequest ovrreqUNDEF = 0xffffffff;
const size_t oprmctrlPARAM_MAX_SIZE = ovrctrlPARAM_MAX_SIZE - 16;
typedef longword OPrimitiveRequest;
const OPrimitiveRequest oprmreqUNDEF = 0xffffffff;

/* Design data found by OPENR::FindDesignData. */
typedef longword ODesignDataID;
const ODesignDataID odesigndataID_UNDEF = 0xffffffff;

/* The positions of the volume switch. */
typedef byte OVolumeSwitch;
const OVolumeSwitch ovolumeSW0 = 0;
const OVolumeSwitch ovolumeSW1 = 1;
const OVolumeSwitch ovolumeSW2 = 2;
const OVolumeSwitch ovolumeSW3 = 3;

#endif
