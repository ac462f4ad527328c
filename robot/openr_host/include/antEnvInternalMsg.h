/* klopfdog's host OPEN-R SDK: <antEnvInternalMsg.h>, the messages to the ANT stack
 * itself: create an endpoint, create or destroy a shared buffer, and the
 * start-up parameters of an ANT application. */
#ifndef _antEnvInternalMsg_H_
#define _antEnvInternalMsg_H_

#include <antEnvBaseMsg.h>
#include <antSharedBuffer.h>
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

struct antEnvCreateEndpointMsg : public antEnvMsg {
 public:
  antError error;
  int32 protocol; /* an EndpointType_ */
  int32 poolSize;
  antModuleRef moduleRef; /* the new endpoint */

 public:
  antEnvCreateEndpointMsg() : antEnvMsg() {}
  antEnvCreateEndpointMsg(int32 _protocol, int32 _poolSize = 0);

  antError Reply(antError _error);
};

struct antEnvCreateSharedBufferMsg : public antEnvMsg {
 public:
  antError error;
  uint32 size;
  antSharedBuffer buffer;

 public:
  antEnvCreateSharedBufferMsg() : antEnvMsg() {}
  antEnvCreateSharedBufferMsg(uint32 _size);

  antError Reply(antError _error);
};

struct antEnvDestroySharedBufferMsg : public antEnvMsg {
 public:
  antError error;
  antSharedBuffer buffer;

 public:
  antEnvDestroySharedBufferMsg() : antEnvMsg() {}
  antEnvDestroySharedBufferMsg(antSharedBuffer& _buffer);

  antError Reply(antError _error);
};

/* Start-up parameters: a key and an integer or a string. */
#define ANTENV_KEY_LENGTH_MAX 32
#define ANTENV_VALUE_LENGTH_MAX 32

enum { antEnv_InitParam_Int32 = -1, antEnv_InitParam_String = -2 };

struct antEnvInitSetParamMsg : public antEnvMsg {
 public:
  int32 paramType;
  char key[ANTENV_KEY_LENGTH_MAX];
  union {
    char str[ANTENV_VALUE_LENGTH_MAX];
    int32 i32;
  } value;

  antError error;

 public:
  antEnvInitSetParamMsg() : antEnvMsg() {}
  antEnvInitSetParamMsg(const char*, int32);
  antEnvInitSetParamMsg(const char*, const char*);

  antError Reply(antError _error);

  antEnvInitSetParamMsg& operator=(antEnvInitSetParamMsg& _msg);
};

struct antEnvInitGetParamMsg : public antEnvMsg {
 public:
  int32 paramType;
  char key[ANTENV_KEY_LENGTH_MAX];

  union {
    char str[ANTENV_VALUE_LENGTH_MAX];
    int32 i32;
  } value;

  antError error;

 public:
  antEnvInitGetParamMsg() : antEnvMsg() {}
  antEnvInitGetParamMsg(const char*);

  antError Reply(antError _error);

  antEnvInitGetParamMsg& operator=(antEnvInitGetParamMsg& _msg);
};

struct antEnvInitStartMsg : public antEnvMsg {
 public:
  antError error;

 public:
  antEnvInitStartMsg();

  antError Reply(antError _error);
};

inline antEnvCreateEndpointMsg::antEnvCreateEndpointMsg(int32 _protocol, int32 _poolSize)
    : antEnvMsg(antEnv_Operation_CreateEndpoint, Entry_antEnv_External),
      protocol(_protocol),
      poolSize(_poolSize) {}

inline antError antEnvCreateEndpointMsg::Reply(antError _error) {
  error = _error;
  return antEnvMsg::Reply();
}

inline antEnvCreateSharedBufferMsg::antEnvCreateSharedBufferMsg(uint32 _size)
    : antEnvMsg(antEnv_Operation_CreateSharedBuffer, Entry_antEnv_External), size(_size) {}

inline antError antEnvCreateSharedBufferMsg::Reply(antError _error) {
  error = _error;
  return antEnvMsg::Reply();
}

inline antEnvDestroySharedBufferMsg::antEnvDestroySharedBufferMsg(antSharedBuffer& _buffer)
    : antEnvMsg(antEnv_Operation_DestroySharedBuffer, Entry_antEnv_External), buffer(_buffer) {}

inline antError antEnvDestroySharedBufferMsg::Reply(antError _error) {
  error = _error;
  return antEnvMsg::Reply();
}

inline antEnvInitSetParamMsg::antEnvInitSetParamMsg(const char* _key, int32 _value)
    : antEnvMsg(antEnv_Operation_InitSetParam, Entry_antEnv_Initialize), paramType(antEnv_InitParam_Int32) {
  strncpy(key, _key, ANTENV_KEY_LENGTH_MAX);
  value.i32 = _value;
}

inline antEnvInitSetParamMsg::antEnvInitSetParamMsg(const char* _key, const char* _value)
    : antEnvMsg(antEnv_Operation_InitSetParam, Entry_antEnv_Initialize), paramType(antEnv_InitParam_String) {
  strncpy(key, _key, ANTENV_KEY_LENGTH_MAX);
  strncpy(value.str, _value, ANTENV_VALUE_LENGTH_MAX);
}

inline antError antEnvInitSetParamMsg::Reply(antError _error) {
  error = _error;
  return antEnvMsg::Reply();
}

inline antEnvInitSetParamMsg& antEnvInitSetParamMsg::operator=(antEnvInitSetParamMsg& _msg) {
  paramType = _msg.paramType;
  strncpy(key, _msg.key, ANTENV_KEY_LENGTH_MAX);
  if (paramType == antEnv_InitParam_Int32)
    value.i32 = _msg.value.i32;
  else
    strncpy(value.str, _msg.value.str, ANTENV_VALUE_LENGTH_MAX);
  error = _msg.error;
  antEnvMsg::operator=(_msg);
  return *this;
}

inline antEnvInitGetParamMsg::antEnvInitGetParamMsg(const char* _key)
    : antEnvMsg(antEnv_Operation_InitGetParam, Entry_antEnv_Initialize) {
  strncpy(key, _key, ANTENV_KEY_LENGTH_MAX);
}

inline antError antEnvInitGetParamMsg::Reply(antError _error) {
  error = _error;
  return antEnvMsg::Reply();
}

inline antEnvInitGetParamMsg& antEnvInitGetParamMsg::operator=(antEnvInitGetParamMsg& _msg) {
  paramType = _msg.paramType;
  strncpy(key, _msg.key, ANTENV_KEY_LENGTH_MAX);
  if (paramType == antEnv_InitParam_Int32)
    value.i32 = _msg.value.i32;
  else
    strncpy(value.str, _msg.value.str, ANTENV_VALUE_LENGTH_MAX);
  error = _msg.error;
  antEnvMsg::operator=(_msg);
  return *this;
}

inline antEnvInitStartMsg::antEnvInitStartMsg()
    : antEnvMsg(antEnv_Operation_InitStart, Entry_antEnv_Initialize) {}

inline antError antEnvInitStartMsg::Reply(antError _error) {
  error = _error;
  return antEnvMsg::Reply();
}

#endif
