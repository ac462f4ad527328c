/* klopfdog's host OPEN-R SDK: <antEnvInternalMsg.h>, the messages to the ANT stack
 * itself: create an endpoint, create or destroy a shared buffer, and the
 * start-up parameters of an ANT application. */
#ifndef _antEnvInternalMsg_H_
#define _antEnvInternalMsg_H_

#include <antEnvBaseMsg.h>
#include <antSharedBuffer.h>
#include <openr_host/ant_msg.h>
#include <string.h>

/* Operations of Entry_antEnv_External (negative: the upper 16 bits belong to the selector). */
enum {
  antEnv_Operation_CreateEndpoint = -1,
  antEnv_Operation_CreateSharedBuffer = -2,
  antEnv_Operation_DestroySharedBuffer = -3
};
/* Operations of Entry_antEnv_Initialize. */
enum {
  antEnv_Operation_InitSetParam = -1,
  antEnv_Operation_InitStart = -2,
  antEnv_Operation_InitGetParam = -3
};

namespace openr_host {
/* The stack's own answers carry an antError, ANT_FAIL until it replies. */
typedef ReplyMsg<antError, ANT_FAIL> AntReplyMsg;
}  // namespace openr_host

struct antEnvCreateEndpointMsg : public openr_host::AntReplyMsg {
  int32 protocol; /* an EndpointType_ */
  int32 poolSize;
  antModuleRef moduleRef; /* the new endpoint */

  antEnvCreateEndpointMsg() {}
  antEnvCreateEndpointMsg(int32 _protocol, int32 _poolSize = 0)
      : openr_host::AntReplyMsg(antEnv_Operation_CreateEndpoint, Entry_antEnv_External),
        protocol(_protocol),
        poolSize(_poolSize) {}
};

struct antEnvCreateSharedBufferMsg : public openr_host::AntReplyMsg {
  uint32 size;
  antSharedBuffer buffer;

  antEnvCreateSharedBufferMsg() {}
  antEnvCreateSharedBufferMsg(uint32 _size)
      : openr_host::AntReplyMsg(antEnv_Operation_CreateSharedBuffer, Entry_antEnv_External), size(_size) {}
};

struct antEnvDestroySharedBufferMsg : public openr_host::AntReplyMsg {
  antSharedBuffer buffer;

  antEnvDestroySharedBufferMsg() {}
  antEnvDestroySharedBufferMsg(antSharedBuffer& _buffer)
      : openr_host::AntReplyMsg(antEnv_Operation_DestroySharedBuffer, Entry_antEnv_External),
        buffer(_buffer) {}
};

/* Start-up parameters: a key and an integer or a string. */
#define ANTENV_KEY_LENGTH_MAX 32
#define ANTENV_VALUE_LENGTH_MAX 32

enum { antEnv_InitParam_Int32 = -1, antEnv_InitParam_String = -2 };

namespace openr_host {
/* What setting and getting a start-up parameter share: the key, the value and its type. */
struct ParamMsg : public openr_host::AntReplyMsg {
  int32 paramType;
  char key[ANTENV_KEY_LENGTH_MAX];
  union {
    char str[ANTENV_VALUE_LENGTH_MAX];
    int32 i32;
  } value;

  ParamMsg() {}
  ParamMsg(int32 _operation, const char* _key, int32 _paramType)
      : openr_host::AntReplyMsg(_operation, Entry_antEnv_Initialize), paramType(_paramType) {
    strncpy(key, _key, ANTENV_KEY_LENGTH_MAX);
  }

  /* The assignment of both messages: the string only when the value is one. */
  void CopyParam(ParamMsg& _msg) {
    paramType = _msg.paramType;
    strncpy(key, _msg.key, ANTENV_KEY_LENGTH_MAX);
    if (paramType == antEnv_InitParam_Int32)
      value.i32 = _msg.value.i32;
    else
      strncpy(value.str, _msg.value.str, ANTENV_VALUE_LENGTH_MAX);
    error = _msg.error;
    antEnvMsg::operator=(_msg);
  }
};
}  // namespace openr_host

struct antEnvInitSetParamMsg : public openr_host::ParamMsg {
  antEnvInitSetParamMsg() {}
  antEnvInitSetParamMsg(const char* _key, int32 _value)
      : ParamMsg(antEnv_Operation_InitSetParam, _key, antEnv_InitParam_Int32) {
    value.i32 = _value;
  }
  antEnvInitSetParamMsg(const char* _key, const char* _value)
      : ParamMsg(antEnv_Operation_InitSetParam, _key, antEnv_InitParam_String) {
    strncpy(value.str, _value, ANTENV_VALUE_LENGTH_MAX);
  }

  antEnvInitSetParamMsg& operator=(antEnvInitSetParamMsg& _msg) {
    CopyParam(_msg);
    return *this;
  }
};

/* Answered with the parameter's type and value. */
struct antEnvInitGetParamMsg : public openr_host::ParamMsg {
  antEnvInitGetParamMsg() {}
  antEnvInitGetParamMsg(const char* _key)
      : ParamMsg(antEnv_Operation_InitGetParam, _key, antEnv_InitParam_Int32) {}

  antEnvInitGetParamMsg& operator=(antEnvInitGetParamMsg& _msg) {
    CopyParam(_msg);
    return *this;
  }
};

struct antEnvInitStartMsg : public openr_host::AntReplyMsg {
  antEnvInitStartMsg() : openr_host::AntReplyMsg(antEnv_Operation_InitStart, Entry_antEnv_Initialize) {}
};

#endif
