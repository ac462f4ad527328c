/* klopfdog host OPEN-R: the data that passes between the objects and the robot:
 * command vectors (joints, LEDs, camera), sensor frame vectors, sound, camera
 * images, colour detection tables, the primitive map. A vector is laid out as one
 * block: vectorInfo, then numData info entries, then the data each entry points at
 * through dataOffset, counted in bytes from &vectorInfo. Sizes in the comments are
 * the robot's (32-bit); on a 64-bit host the pointer fields are wider. */
#ifndef KLOPFDOG_OPENR_ODATAFORMATS_H
#define KLOPFDOG_OPENR_ODATAFORMATS_H

#include <OPENR/OPENR.h>
#include <OPENR/OUnits.h>

/* What a vector or one of its entries holds, with its unit. */
typedef longword ODataType;
const ODataType odataUNDEF = 0;
const ODataType odataNO_DIMENSION = 1;
const ODataType odataLENGTH = 2;            /* micrometres */
const ODataType odataMASS = 3;              /* milligrams */
const ODataType odataTIME = 4;              /* microseconds */
const ODataType odataDATE = 5;              /* a time_t, UTC */
const ODataType odataANGULAR = 6;           /* micro-radians */
const ODataType odataVELOCITY = 7;          /* micrometres per second */
const ODataType odataFORCE = 8;             /* micro-newtons */
const ODataType odataACCELERATION = 9;      /* micrometres per second squared */
const ODataType odataANGULAR_VELOCITY = 10; /* micro-radians per second */
const ODataType odataTEMPERATURE = 11;      /* micro-degrees Celsius */
const ODataType odataPRESSURE = 12;         /* micro-pascals */
const ODataType odataPERCENTAGE = 13;       /* millionths of a percent */
const ODataType odataSWITCH = 14;           /* oswitchON / oswitchOFF */
const ODataType odataLED = 15;              /* oledON / oledOFF */
const ODataType odataSOUND = 16;
const ODataType odataIMAGE = 17;
const ODataType odataJOINT_VALUE = 18; /* micro-radians or micrometres */
const ODataType odataFBK_YCrCb = 19;   /* a camera image, Y, Cr and Cb bands */
const ODataType odataFBK_CDT = 20;     /* a colour detection image */
const ODataType odataCDT = 21;         /* a colour detection table */
const ODataType odataPRIMITIVE_INFO = 22;
const ODataType odataCPC_INFO = 23;
const ODataType odataFBK_YCrCb_HPF = 24; /* a camera image with high-pass bands */
const ODataType odataJOINT_COMMAND = 256;
const ODataType odataCAMERA_COMMAND = 257;
const ODataType odataLED_COMMAND = 258;
const ODataType odataJOINT_COMMAND2 = 259;
const ODataType odataLED_COMMAND2 = 260;
const ODataType odataJOINT_COMMAND3 = 261;
const ODataType odataJOINT_COMMAND4 = 262;
const ODataType odataLED_COMMAND3 = 263;
const ODataType odataRAW_JOINT_COMMAND = 512;
const ODataType odataRAW_CAMERA_COMMAND = 513;
const ODataType odataRAW_LED_COMMAND = 514;
const ODataType odataRAW_JOINT_COMMAND2 = 515;
const ODataType odataCOMMAND_VECTOR = 1024;
const ODataType odataSENSOR_FRAME_VECTOR = 1025;
const ODataType odataSOUND_VECTOR = 1026;
const ODataType odataFBKIMAGE_VECTOR = 1027;
const ODataType odataCDT_VECTOR = 1028;
const ODataType odataPRIMITIVE_MAP = 1029;
const ODataType odataCPC_TREE = 1030;
const ODataType odataDONT_CARE = 0xffffffff;

typedef longword OSwitchValue;
const OSwitchValue oswitchOFF = 0;
const OSwitchValue oswitchON = 1;

typedef longword OLEDValue;
const OLEDValue oledOFF = 0;
const OLEDValue oledON = 1;

/* The two modes of an LED3 (the ERS-7's face and head LEDs). */
typedef word OLED3Mode;
const OLED3Mode oled3_MODE_UNDEF = 0xffff;
const OLED3Mode oled3_MODE_A = 0;
const OLED3Mode oled3_MODE_B = 1;

/* The two states of a Joint3 and of a Joint4 (the ERS-7's ears). */
typedef longword OJointValue3;
const OJointValue3 ojoint3_STATE_UNDEF = 0xffffffff;
const OJointValue3 ojoint3_STATE0 = 0;
const OJointValue3 ojoint3_STATE1 = 1;

typedef longword OJointValue4;
const OJointValue4 ojoint4_STATE_UNDEF = 0xffffffff;
const OJointValue4 ojoint4_STATE0 = 0;
const OJointValue4 ojoint4_STATE1 = 1;

/* Camera command requests and their parameters. */
typedef word OCameraRequest;
const OCameraRequest ocamreqAE_OFF = 0;
const OCameraRequest ocamreqAE_ON = 1;
const OCameraRequest ocamreqSET_AWB_MODE = 2;
const OCameraRequest ocamreqDRAW_BOX = 3;

const byte ocamparamAWB_AUTO_MODE = 0;
const byte ocamparamAWB_INDOOR_MODE = 1;
const byte ocamparamAWB_OUTDOOR_MODE = 2;
const byte ocamparamAWB_USER_MODE = 3;
const byte ocamparamAWB_FL_MODE = 4; /* fluorescent light */

const byte ocamparamBOX1 = 1;
const byte ocamparamBOX2 = 2;

/* The head of every data vector: where the block is, what it holds, how many
 * entries it has, its sync key. 192 bytes on the robot. */
const size_t odataOPTIONAL_MAX = 128;

struct ODataVectorInfo {
  MemoryRegionID memRegionID;
  void* physAddr;
  size_t offset;
  size_t totalSize;
  ODataType type;
  size_t infoOffset;
  size_t infoSize;
  size_t maxNumData;
  size_t numData;
  OVRSyncKey syncKey;
  longword wait;
  size_t optOffset;
  size_t optSize;
  longword padding[3];
  byte optional[odataOPTIONAL_MAX];
};

/* ---- What the vectors share ---- */

namespace openr_host {

/* A vector: its ODataVectorInfo, then its entries (N, or as many as vectorInfo says,
 * past the end of info). */
template <class Info, size_t N = 1>
struct InfoArray {
  ODataVectorInfo vectorInfo;
  Info info[N];

  Info* GetInfo(int index) { return &info[index]; }
};

/* A vector whose entries' data stand dataOffset bytes from its start. */
template <class Info, class Data>
struct InfoVector : public InfoArray<Info> {
  void SetNumData(size_t ndata) { this->vectorInfo.numData = ndata; }
  Data* GetData(int index) { return (Data*)((byte*)&this->vectorInfo + this->info[index].dataOffset); }
};

/* An entry of a command or a sensor frame vector: which primitive, what kind of data,
 * how many frames (frameNumber: the first's). 32 bytes on the robot. */
struct FramesInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;
  size_t numFrames;
  size_t frameSize;
  size_t dataOffset;
  size_t dataSize;
  longword padding[1];

  void Set(ODataType t, OPrimitiveID id, size_t nframes) {
    type = t;
    primitiveID = id;
    numFrames = nframes;
  }
};

}  // namespace openr_host

/* ---- Commands ---- */

/* A command entry holds up to this many frames of 8 ms. */
const size_t ocommandMAX_FRAMES = 16;

/* One frame of any command, 8 bytes; the types below are its readings. */
struct OCommandValue {
  slongword value[2];
};

/* odataJOINT_COMMAND: a position with its P, I and D gains. */
struct OJointCommandValue {
  slongword value;
  byte p;
  byte i;
  byte d;
  byte padding;

  void Set(slongword val, byte kp, byte ki, byte kd);
};

/* odataJOINT_COMMAND2: a position, micro-radians. */
struct OJointCommandValue2 {
  slongword value;
  slongword padding;
};

/* odataJOINT_COMMAND3: one of two states. */
struct OJointCommandValue3 {
  OJointValue3 value;
  word reserved; /* the virtual robot's */
  word padding;
};

/* odataJOINT_COMMAND4: one of two states, held for period frames of 8 ms. */
struct OJointCommandValue4 {
  OJointValue4 value;
  word period;
  word reserved; /* the virtual robot's */
};

struct OCameraCommandValue {
  OCameraRequest request;
  byte param[6];
};

/* odataLED_COMMAND: on or off, held for period units of 128 ms (16 frames). */
struct OLEDCommandValue {
  OLEDValue led;
  word period;
  word padding;
};

/* odataLED_COMMAND2: on or off, held for period frames of 8 ms. */
struct OLEDCommandValue2 {
  OLEDValue led;
  word period;
  word reserved; /* the virtual robot's */
};

/* odataLED_COMMAND3: an intensity 0..255 in a mode, held for period frames of 8 ms. */
struct OLEDCommandValue3 {
  sword intensity;
  OLED3Mode mode;
  word period;
  word reserved; /* the virtual robot's */
};

/* The raw commands: device signals rather than physical units. */
struct ORawJointCommandValue {
  word signal;
  byte p;
  byte i;
  byte d;
  byte padding[3];

  void Set(word sig, byte kp, byte ki, byte kd);
};

struct ORawJointCommandValue2 {
  word signal;
  word padding[3];
};

struct ORawCameraCommandValue {
  word signal;
  word padding[3];

  void Set(word sig) { signal = sig; }
};

struct ORawLEDCommandValue {
  word signal;
  word padding[3];

  void Set(word sig) { signal = sig; }
};

/* One entry of a command vector. */
struct OCommandInfo : public openr_host::FramesInfo {};

/* The frames of one command entry, 128 bytes. */
struct OCommandData {
  OCommandValue value[ocommandMAX_FRAMES];
};

/* What an object sends to the effector. */
struct OCommandVectorData : public openr_host::InfoVector<OCommandInfo, OCommandData> {};

/* ---- Sensors ---- */

/* A sensor entry holds up to this many frames of 8 ms. */
const size_t osensorframeMAX_FRAMES = 16;
/* The signal of a frame with no reading. */
const word osensorframeINVALID_SIGNAL = 0xffff;
/* What a distance (PSD) sensor reads when it has no reading. */
const slongword opsdINVALID_VALUE = 0;

/* One frame of any sensor, 16 bytes; the types below are its readings. */
struct OSensorValue {
  slongword value;
  word signal;
  word padding[5];
};

struct OAcceleration {
  slongword value; /* micrometres per second squared */
  word signal;
  word padding[5];
};

struct OAngularVelocity {
  slongword value; /* micro-radians per second */
  word signal;
  word padding[5];
};

struct OTemperature {
  slongword value; /* micro-degrees Celsius */
  word signal;
  word padding[5];
};

struct OForce {
  slongword value; /* micro-newtons */
  word signal;
  word padding[5];
};

struct OPressure {
  slongword value; /* micro-pascals */
  word signal;
  word padding[5];
};

struct OLength {
  slongword value; /* micrometres */
  word signal;
  word padding[5];
};

struct OSwitchStatus {
  OSwitchValue value;
  word signal;
  word padding[5];
};

/* A joint's frame: its position, the motor's duty, and the commanded position. */
struct OJointValue {
  slongword value; /* micro-radians */
  word signal;
  sword pwmDuty;
  slongword refValue; /* micro-radians */
  word refSignal;
  word padding[1];

  OJointValue() {}
  OJointValue(slongword val, word sig, sword pwm, slongword rv, word rs) {
    value = val;
    signal = sig;
    pwmDuty = pwm;
    refValue = rv;
    refSignal = rs;
  }
};

/* One entry of a sensor frame vector. */
struct OSensorFrameInfo : public openr_host::FramesInfo {};

/* The frames of one sensor entry, 256 bytes. */
struct OSensorFrameData {
  OSensorValue frame[osensorframeMAX_FRAMES];
};

/* What the robot sends an object each sensor period. */
struct OSensorFrameVectorData : public openr_host::InfoVector<OSensorFrameInfo, OSensorFrameData> {};

/* ---- Sound ---- */

typedef word OSoundFormat;
const OSoundFormat osoundformatUNDEF = 0;
const OSoundFormat osoundformatPCM = 1;
const OSoundFormat osoundformatUSB_MIDI = 2;
const OSoundFormat osoundformatSMF = 3; /* a standard MIDI file */

typedef word OSoundChannel;
const OSoundChannel osoundchannelUNDEF = 0;
const OSoundChannel osoundchannelMONO = 1;
const OSoundChannel osoundchannelSTEREO = 2;

/* One entry of a sound vector. 64 bytes on the robot. */
struct OSoundInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;
  size_t frameSize;
  size_t dataOffset;
  size_t maxDataSize;
  size_t dataSize;
  OSoundFormat format;
  OSoundChannel channel;
  word samplingRate;
  word bitsPerSample;
  size_t actualDataSize;
  longword padding[6];

  void Set(ODataType t, OPrimitiveID id, size_t dsize) {
    type = t;
    primitiveID = id;
    dataSize = dsize;
  }
};

struct OSoundSampleStereo16 {
  sword L;
  sword R;
};

/* What an object plays on the speaker, and what the microphone sends. */
struct OSoundVectorData : public openr_host::InfoVector<OSoundInfo, byte> {};

/* ---- Camera ---- */

/* One layer of a camera image. 32 bytes on the robot. */
struct OFbkImageInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;
  size_t dataOffset;
  size_t dataSize;
  size_t width;
  size_t height;
  size_t padding[1];
};

/* What the camera sends: one entry per layer (H, M, L, C). */
struct OFbkImageVectorData : public openr_host::InfoArray<OFbkImageInfo> {
  void SetPrimitiveID(OPrimitiveID primitiveID) {
    for (size_t i = 0; i < vectorInfo.numData; i++) info[i].primitiveID = primitiveID;
  }
  byte* GetData(int index) { return ((byte*)&vectorInfo + info[index].dataOffset); }
};

/* The layers: high, middle and low resolution, and the colour detection image. */
typedef int OFbkImageLayer;
const OFbkImageLayer ofbkimageLAYER_H = 0;
const OFbkImageLayer ofbkimageLAYER_M = 1;
const OFbkImageLayer ofbkimageLAYER_L = 2;
const OFbkImageLayer ofbkimageLAYER_C = 3;

/* ---- Colour detection tables ---- */

const int ocdtNUM_CHANNELS = 8;

/* The channels, one bit each. */
typedef longword OCdtChannel;
const OCdtChannel ocdtCHANNEL_UNDEF = 0x00;
const OCdtChannel ocdtCHANNEL0 = 0x01;
const OCdtChannel ocdtCHANNEL1 = 0x02;
const OCdtChannel ocdtCHANNEL2 = 0x04;
const OCdtChannel ocdtCHANNEL3 = 0x08;
const OCdtChannel ocdtCHANNEL4 = 0x10;
const OCdtChannel ocdtCHANNEL5 = 0x20;
const OCdtChannel ocdtCHANNEL6 = 0x40;
const OCdtChannel ocdtCHANNEL7 = 0x80;

/* A table has one word per Y segment: Cb max, Cb min, Cr max, Cr min, high to low byte. */
const int ocdtMAX_Y_SEGMENT = 32;
const longword ocdtINIT = 0x80808080;
const longword ocdtCr_MAX_MASK = 0x0000ff00;
const longword ocdtCr_MIN_MASK = 0x000000ff;
const longword ocdtCb_MAX_MASK = 0xff000000;
const longword ocdtCb_MIN_MASK = 0x00ff0000;

/* The table of one channel. 144 bytes. */
struct OCdtInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  OCdtChannel channel;
  longword table[ocdtMAX_Y_SEGMENT];
  longword padding;

  /* An empty table of channel chan. */
  void Init(OPrimitiveID prmID, OCdtChannel chan) {
    type = odataCDT;
    primitiveID = prmID;
    channel = chan;
    for (int i = 0; i < ocdtMAX_Y_SEGMENT; i++) table[i] = ocdtINIT;
  }
  /* The Cr and Cb ranges of one Y segment. */
  void Set(int y_segment, byte cr_max, byte cr_min, byte cb_max, byte cb_min) {
    const longword crMax = ((longword)cr_max << 8) & ocdtCr_MAX_MASK;
    const longword crMin = ((longword)cr_min) & ocdtCr_MIN_MASK;
    const longword cbMax = ((longword)cb_max << 24) & ocdtCb_MAX_MASK;
    const longword cbMin = ((longword)cb_min << 16) & ocdtCb_MIN_MASK;
    table[y_segment] = crMax | crMin | cbMax | cbMin;
  }
};

/* The tables an object gives the camera with OPENR::SetCdtVectorData. */
struct OCdtVectorData : public openr_host::InfoArray<OCdtInfo, ocdtNUM_CHANNELS> {
  void SetNumData(size_t ndata) { vectorInfo.numData = ndata; }
};

/* ---- The robot's design ---- */

/* One primitive of the design. 160 bytes. */
struct OPrimitiveInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  OPrimitiveType primitiveType;
  OSensorType sensorType;
  OStatus primitiveStatus;
  longword padding[3];
  char locator[ovrPATH_MAX + 1];
};

struct OPrimitiveMapData : public openr_host::InfoArray<OPrimitiveInfo> {};

/* One CPC of the tree. 12 bytes. */
struct OCPCInfo {
  ODataType type;
  word cpcClass;
  word cpcSubClass;
  word cpcType;
  word numReceptors;
};

struct OCPCTreeData : public openr_host::InfoArray<OCPCInfo> {};

#endif
