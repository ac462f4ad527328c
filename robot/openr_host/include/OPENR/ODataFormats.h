/* Host stand-in for <OPENR/ODataFormats.h>: the data vectors that pass between the
 * robot and the objects. Field names and order follow the SDK; sizes are the
 * host's (the SDK's byte counts assume ILP32). Each vector is laid out as the SDK
 * describes it: vectorInfo, then numData info entries, then the data they point
 * at through dataOffset (counted from &vectorInfo). C++98. */
#ifndef KLOPFDOG_OPENR_HOST_ODATAFORMATS_H
#define KLOPFDOG_OPENR_HOST_ODATAFORMATS_H

#include <Types.h>

typedef longword ODataType;
typedef longword OPrimitiveID;
typedef longword OVRSyncKey;

const OPrimitiveID oprimitiveID_UNDEF = 0xffffffffu;

const ODataType odataJOINT_VALUE = 18;
const ODataType odataFBK_YCrCb = 19;
const ODataType odataJOINT_COMMAND2 = 259;
const ODataType odataCOMMAND_VECTOR = 1024;
const ODataType odataSENSOR_FRAME_VECTOR = 1025;
const ODataType odataFBKIMAGE_VECTOR = 1027;

const size_t ocommandMAX_FRAMES = 16;
const size_t osensorframeMAX_FRAMES = 16;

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
  byte optional[128];
};

/* Commands */
struct OCommandInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;
  size_t numFrames;
  size_t frameSize;
  size_t dataOffset;
  size_t dataSize;
  longword padding;

  void Set(ODataType t, OPrimitiveID id, size_t frames) {
    type = t;
    primitiveID = id;
    numFrames = frames;
  }
};

struct OCommandValue {
  slongword value[2];
};

struct OCommandData {
  OCommandValue value[ocommandMAX_FRAMES];
};

struct OJointCommandValue2 {
  slongword value; /* micro-radians */
  slongword padding;
};

struct OCommandVectorData {
  ODataVectorInfo vectorInfo;
  OCommandInfo info[1];

  void SetNumData(size_t n) { vectorInfo.numData = n; }
  OCommandInfo* GetInfo(int i) { return &info[i]; }
  OCommandData* GetData(int i) {
    return reinterpret_cast<OCommandData*>(reinterpret_cast<byte*>(&vectorInfo) + info[i].dataOffset);
  }
  const OCommandInfo* GetInfo(int i) const { return &info[i]; }
  const OCommandData* GetData(int i) const {
    return reinterpret_cast<const OCommandData*>(reinterpret_cast<const byte*>(&vectorInfo) +
                                                 info[i].dataOffset);
  }
};

/* Sensors */
struct OSensorValue {
  slongword value;
  word signal;
  word padding[5];
};

struct OJointValue {
  slongword value; /* micro-radians */
  word signal;
  sword pwmDuty;
  slongword refValue;
  word refSignal;
  word padding;
};

struct OSensorFrameInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber; /* of the first frame in this vector */
  size_t numFrames;
  size_t frameSize;
  size_t dataOffset;
  size_t dataSize;
  longword padding;
};

struct OSensorFrameData {
  OSensorValue frame[osensorframeMAX_FRAMES];
};

struct OSensorFrameVectorData {
  ODataVectorInfo vectorInfo;
  OSensorFrameInfo info[1];

  void SetNumData(size_t n) { vectorInfo.numData = n; }
  OSensorFrameInfo* GetInfo(int i) { return &info[i]; }
  OSensorFrameData* GetData(int i) {
    return reinterpret_cast<OSensorFrameData*>(reinterpret_cast<byte*>(&vectorInfo) + info[i].dataOffset);
  }
  const OSensorFrameInfo* GetInfo(int i) const { return &info[i]; }
  const OSensorFrameData* GetData(int i) const {
    return reinterpret_cast<const OSensorFrameData*>(reinterpret_cast<const byte*>(&vectorInfo) +
                                                     info[i].dataOffset);
  }
};

/* Camera */
const int ofbkimageLAYER_H = 0;
const int ofbkimageLAYER_M = 1;
const int ofbkimageLAYER_L = 2;
const int ofbkimageLAYER_C = 3;

struct OFbkImageInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;
  size_t dataOffset;
  size_t dataSize;
  size_t width;
  size_t height;
  longword padding;
};

struct OFbkImageVectorData {
  ODataVectorInfo vectorInfo;
  OFbkImageInfo info[1];

  OFbkImageInfo* GetInfo(int i) { return &info[i]; }
  byte* GetData(int i) { return reinterpret_cast<byte*>(&vectorInfo) + info[i].dataOffset; }
};

#endif
