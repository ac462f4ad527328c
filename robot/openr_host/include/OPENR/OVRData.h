/* klopfdog host OPEN-R: OVRData, one data vector named in a message to the virtual robot. */
#ifndef KLOPFDOG_OPENR_OVRDATA_H
#define KLOPFDOG_OPENR_OVRDATA_H

#include <OPENR/ODataFormats.h>

/* The most vectors one message names. */
const size_t ovrdataMAX_SIZE = 8;

/* 16 bytes on the robot. */
struct OVRData {
  OStatus status;
  ODataType type;
  MemoryRegionID dataVectorID;
  size_t offset;

  OVRData() : status(oUNDEF), type(odataUNDEF), dataVectorID(0), offset(0) {}
  OVRData(ODataType t, MemoryRegionID id) : status(oUNDEF), type(t), dataVectorID(id), offset(0) {}
  OVRData(OStatus s, ODataType t, MemoryRegionID id) : status(s), type(t), dataVectorID(id), offset(0) {}

  void Set(ODataType t, MemoryRegionID id) {
    status = oUNDEF;
    type = t;
    dataVectorID = id;
    offset = 0;
  }
  void Set(OStatus s, ODataType t, MemoryRegionID id) {
    status = s;
    type = t;
    dataVectorID = id;
    offset = 0;
  }
};

#endif
