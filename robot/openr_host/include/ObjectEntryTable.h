/* klopfdog's host OPEN-R SDK: <ObjectEntryTable.h>, the table of an object's entry points
 * (selector, function) that a hand-written stub defines instead of stubgen2's, and the
 * object's Prologue. On the host the runtime defines Prologue (it does nothing: the
 * emulator's loader prepares the object) so that ENTRY_UNDEF links. */
#ifndef _ObjectEntryTable_h_DEFINED
#define _ObjectEntryTable_h_DEFINED

#include <Types.h>

struct ObjectEntry {
  Selector selector;
  Entry entry;
};

struct InitInfo;

#ifdef __cplusplus
extern "C" void Prologue(InitInfo*);
#else
extern void Prologue(InitInfo*);
#endif

/* Defined by the object's stub, ended by an entry of selector UNDEF. */
extern ObjectEntry ObjectEntryTable[];

/* The entry of a selector the object does not answer. */
#define ENTRY_UNDEF ((Entry)Prologue)

#endif
