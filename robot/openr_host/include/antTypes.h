/* klopfdog's host OPEN-R SDK: <antTypes.h>, the ANT network stack's basic types
 * and result codes. The integer types are Types.h's (fixed width here; long-based
 * on the robot). */
#ifndef _antTypes_H_
#define _antTypes_H_

#include <OID.h>
#include <antIOStream.h>

typedef int32_t int32;
typedef uint32_t uint32;
typedef short int16;
typedef unsigned short uint16;

typedef int boolean;
typedef unsigned char byte;

#ifndef FALSE
#define FALSE 0
#define TRUE 1
#endif

typedef OID antObjectID;

enum antError {
  ANT_SUCCESS = 0,

  /* general */
  ANT_FAIL = 1,
  ANT_NOMEMORY = 2,
  ANT_INVALIDPTR = 3,
  ANT_NO_STATE_TRANSITION = 4,

  /* service data units and their pools */
  ANT_SDU_BADRANGE = 5,
  ANT_SDU_NOMORE_DATACELL = 6,
  ANT_SDU_NOOWNER = 7,
  ANT_SDUPOOL_ALLOCATED = 8,
  ANT_SDUPOOL_NOTASSIGNED = 9,

  /* queues */
  ANT_QUEUE_EMPTY = 10,
  ANT_QUEUE_STATE = 11,
  ANT_QUEUE_CLOSED = 12,
  ANT_QUEUE_REJECTED = 13,
  ANT_QUEUE_BLOCKED = 14,

  ANT_INVALIDMODULEID = 15,

  /* timers */
  ANT_TMR_TYPE_INVALID = 16,
  ANT_TMR_MAXNMBR_REACHED = 17,

  ANT_NOMESSAGES = 18,

  /* names */
  ANT_NAMING_ENTRY_EXISTS = 19,
  ANT_NAMING_NO_SUCH_NAME = 20,
  ANT_NAMING_NAME_INVALID = 21,

  /* the registry */
  ANT_REGISTRY_DUPLICATE_KEY = 22,
  ANT_REGISTRY_NO_KEY = 23,
  ANT_REGISTRY_WRONG_TYPE = 24,
  ANT_REGISTRY_INVALID_KEY = 25,
  ANT_REGISTRY_INVALID_VALUE = 26,

  ANT_ENDPOINT_NOFACTORY = 27,

  /* the application's start */
  ANT_NOT_INITIALIZED = 28,
  ANT_INITIALIZING = 29
};

enum antNotification { ANT_SDUMEMORY_AVAILABLE = (1 << 0) };

/* The name of a result code, and printing it. */
const char* antErrorString(antError error);
OSTREAM& operator<<(OSTREAM& os, antError error);

#ifdef ANT_INTERNAL
/* For the stack's own modules. */
extern "C" void antMain();
typedef void (*antQueueCallback)(antError, void*);
#endif

#endif
