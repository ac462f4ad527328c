/* klopfdog's host OPEN-R SDK: <Types.h>, Aperios' basic types.
 *
 * On the robot (ILP32) the 32-bit types are long-based; here they are the
 * fixed-width types, so that every struct built from them has the same size and
 * layout on the host (LP64) as on the dog. size_t is the system's own. */
#ifndef _Types_h_DEFINED
#define _Types_h_DEFINED

#include <stddef.h>
#include <stdint.h>

typedef unsigned char byte;
typedef unsigned short word;
typedef uint32_t longword;
typedef char sbyte;
typedef short sword;
typedef int32_t slongword;
typedef byte* pbyte;
typedef word* pword;
typedef int* plongword;

typedef uint32_t magicword;
typedef unsigned char u_char;
typedef unsigned short u_short;
typedef unsigned int u_int;
/* As the SDK and the system's <sys/types.h>, which declares the same name. */
typedef unsigned long u_long;

typedef char int8;
typedef unsigned char uint8;
typedef short int16;
typedef unsigned short uint16;
typedef int32_t int32;
typedef uint32_t uint32;
/* long, as in the SDK: 32 bits on the robot, 64 on the host (where it is int64_t,
 * which other libraries may declare under the same names). No SDK struct uses them. */
typedef long int64;
typedef unsigned long uint64;

/* The SDK defines size_t itself unless _SIZE_T is set; the host takes <stddef.h>'s. */
#ifndef _SIZE_T
#define _SIZE_T
#endif

#if defined(_BOOL) || defined(__GNUC__)
#define __BOOL_DEFINED
#endif
#ifndef __BOOL_DEFINED
#define bool int
#define true 1
#define false 0
#define __BOOL_DEFINED
#endif

#ifndef NULL
#define NULL 0
#endif

#ifndef TRUE
#define TRUE (!NULL)
#define FALSE NULL
#endif

typedef bool Boolean;

typedef slongword sError;
typedef longword Selector;

typedef byte* VirtualAddress;
typedef void* PhysicalAddress;

/* "No such entry". */
#ifdef __cplusplus
const Selector UNDEF = 0xffffffff;
#else
#define UNDEF 0xffffffff
#endif

/* A block aligned for every type; AlignedSize counts such blocks for a size in bytes. */
typedef long double AlignedBlock;
#define AlignedSize(size) (((size) + (sizeof(AlignedBlock) - 1)) / sizeof(AlignedBlock))

/* An object's entry point. */
typedef void (*Entry)(...);

/* Kernel structures, known to programs by pointer only. */
#ifdef __cplusplus
struct Context;
struct EntryTable;
struct Thread;
struct Object;
struct ExecSpace;
#else
typedef struct Context Context;
typedef struct EntryTable EntryTable;
typedef struct Thread Thread;
typedef struct Object Object;
typedef struct ExecSpace ExecSpace;
#endif
typedef Context* CName;
typedef EntryTable* EntryTableID;
typedef Thread* ThreadID;
typedef Object* ObjectPtr;

#define EXECSPACEID_UNDEF 0
#define EXECSPACEID_ALL 1
typedef ExecSpace* ExecSpaceID;
#define EXECSPACEID_ISVALID(x) ((x) != EXECSPACEID_UNDEF)
#define EXECSPACEID_MAKEINVALID(x) ((x) = EXECSPACEID_UNDEF)

/* Shared memory. */
typedef unsigned int MemoryRegionID;
typedef MemoryRegionID SharedMemoryRegionID;
typedef enum { MEMPROTINFO_INVALID = 0, MEMPROTINFO_R = 1, MEMPROTINFO_RW = 2 } MemoryProtectionInfo;
typedef MemoryProtectionInfo SharedMemoryProtectionInfo;

#endif
