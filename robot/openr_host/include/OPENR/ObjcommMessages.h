/* klopfdog host OPEN-R: the messages between a subject and its observers: control
 * (add or remove an observer) and its reply, ready (assert or deassert, handing back
 * the regions the observer is done with), notify (the regions sent), and the same
 * for protocol version 1.0. */
#ifndef KLOPFDOG_OPENR_OBJCOMMMESSAGES_H
#define KLOPFDOG_OPENR_OBJCOMMMESSAGES_H

#include <Types.h>
#include <OPENR/OPENR.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/OMemoryLocator.h>
#include <OPENR/ObjcommTypes.h>
#include "SharedMemoryAllocator.h"
#include "RCRegion.h"

const OMessageType omsgCONTROL = OMessageSystemBase + 12;
const OMessageType omsgCONTROL_REPLY = OMessageSystemBase + 13;
const OMessageType omsgREADY = OMessageSystemBase + 14;
const OMessageType omsgNOTIFY = OMessageSystemBase + 15;
const OMessageType omsgCONTROL_V21 = OMessageSystemBase + 256;
const OMessageType omsgCONTROL_REPLY_V21 = OMessageSystemBase + 257;
const OMessageType omsgREADY_V21 = OMessageSystemBase + 258;
const OMessageType omsgNOTIFY_V21 = OMessageSystemBase + 259;
const OMessageType omsgNOTIFY_L10 = OMessageSystemBase + 260;
const OMessageType omsgREADY_V22 = OMessageSystemBase + 261;
const OMessageType omsgNOTIFY_V22 = OMessageSystemBase + 262;

/* An observer asks a subject to add or remove it, with its buffer control
 * parameters (skip, min, max). */
struct OControlMessage {
  OMessageType msgType;
  ObjcommCommand command;
  ObserverID observerID;
  size_t d_skip;
  size_t d_min;
  size_t d_max;
  char subName[oserviceNAME_MAX + 1];

  OControlMessage()
      : msgType(omsgCONTROL), command(objcommCMD_UNDEF), observerID(), d_skip(0), d_min(1), d_max(1) {}
  OControlMessage(ObjcommCommand c, ObserverID o, size_t skip, size_t min, size_t max, const char* s)
      : msgType(omsgCONTROL), command(c), observerID(o), d_skip(skip), d_min(min), d_max(max) {
    strcpy(subName, s);
  }
};

struct OControlReplyMessage {
  OMessageType msgType;
  OStatus status;
  SubjectID subjectID;
  MemoryRegionID memID;

  OControlReplyMessage() : msgType(omsgCONTROL_REPLY), status(oUNDEF), subjectID(), memID(0) {}
  OControlReplyMessage(OStatus s, SubjectID r, MemoryRegionID id)
      : msgType(omsgCONTROL_REPLY), status(s), subjectID(r), memID(id) {}
};

/* The most regions one notification carries. */
#define MAX_NUM_DATA 13

struct OReadyMessage {
  OMessageType msgType;
  ObjcommCommand command;
  ObserverID observerID;
  int numOfData;
  RCRegion* rcRegion[MAX_NUM_DATA];

  OReadyMessage() : msgType(omsgREADY_V22), command(objcommCOMMAND_UNDEF), observerID(), numOfData(0) {}
};

/* One region of a notification. */
struct TransferedData {
  RCRegion* srcRCR;
  MemoryRegionID memID;
  unsigned int offset;
  size_t size;
};

/* 224 bytes on the robot. */
struct ONotifyMessage {
  OMessageType msgType;
  SubjectID subjectID;
  short numOfData;
  short numOfNotify;
  TransferedData data[MAX_NUM_DATA];

  ONotifyMessage() : msgType(omsgNOTIFY_V22), subjectID(), numOfData(0), numOfNotify(0) {}
  ~ONotifyMessage() {}

  OStatus Write(RCRegion* rc);
  void Clear() {
    numOfData = 0;
    numOfNotify = 0;
  }
  size_t GetSizeOfMessage() const;
  int NumberOfData() const { return numOfData; }
  int NumberOfNotify() const { return numOfNotify; }
};

/* ---- Protocol version 1.0 ---- */

#include <OPENR/OMemoryLocator.h>

/* The most locators one version 1.0 ready message hands back. */
const int objcommMAX_NUM_UNLOCK = 29;

struct OReadyMessageV10 {
  OMessageType msgType;
  ObjcommCommand command;
  ObserverID observerID;
  int numOfUnlock;
  OMemoryLocator unlock[objcommMAX_NUM_UNLOCK];

  OReadyMessageV10() : msgType(omsgREADY), command(objcommCOMMAND_UNDEF), observerID(), numOfUnlock(0) {
    for (int i = 0; i < objcommMAX_NUM_UNLOCK; i++) unlock[i].MakeInvalid();
  }
};

/* A version 1.0 notification is one message of at most MAX_MESSAGE_SIZE bytes:
 * a header, then its chunks. */
#define MAX_MESSAGE_SIZE 256
#define HEADER_SIZE (sizeof(OMessageType) + sizeof(SubjectID) + sizeof(int) + sizeof(size_t))

/* A chunk that names shared memory. */
struct OChunkSHM {
  ObjcommDataType type;
  OMemoryLocator locator;
};

/* A chunk that carries its bytes, data being the first of them. */
struct OChunkMSG {
  ObjcommDataType type;
  size_t size;
  char data;
};

struct ONotifyMessageV10 {
  ObjcommMessageType msgType;
  SubjectID subjectID;
  int numOfData;
  size_t dataSize;
  char data[MAX_MESSAGE_SIZE - HEADER_SIZE];

  ONotifyMessageV10() : msgType(omsgNOTIFY), subjectID(), numOfData(0), dataSize(0) {}
  ~ONotifyMessageV10() {}

  OStatus SetData(void* data, size_t size);
  OStatus SetData(const OMemoryLocator& l);
  void ClearData();
  size_t GetSizeOfMessage() const;
  int GetNumberOfData() const;
  void* GetDataAddress() const;
};

#endif
