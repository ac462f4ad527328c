/* klopfdog's host OPEN-R SDK: <OPENR/ODataArchive.h>, the SDK's data archives (.ODA files:
 * sounds, motions, LED patterns bundled in one file with a table of contents). An archive
 * is loaded from the stick (Load) or taken from memory the object holds (New) and named by
 * an ODataArchiveID; its files are found by name, or by kind and name, and read by index.
 * The file layout is in docs/openr.md ("Data archives"). */
#ifndef _ODataArchive_h_DEFINED
#define _ODataArchive_h_DEFINED

#include <Types.h>
#include <OPENR/OStatus.h>

/* The SDK's constant (32); the names in an archive's entries have 128 bytes. */
const size_t odaMAX_SIZE = 32;

/* A file's kind: four ASCII characters, little-endian. */
typedef longword ODataArchiveMagic;
const ODataArchiveMagic odamagicUNDEF = 0xffffffff;
const ODataArchiveMagic odamagicOSND = 0x444e534f; /* "OSND": any sound (WAVE or MIDI) */
const ODataArchiveMagic odamagicODAR = 0x5241444f; /* "ODAR": the archive itself */
const ODataArchiveMagic odamagicOMTN = 0x4e544d4f; /* "OMTN": a motion */
const ODataArchiveMagic odamagicWAVE = 0x45564157; /* "WAVE" */
const ODataArchiveMagic odamagicMIDI = 0x4944494d; /* "MIDI" */
const ODataArchiveMagic odamagicLED = 0x0044454c;  /* "LED" */
const ODataArchiveMagic odamagicSYN = 0x004e5953;  /* "SYN" */
const ODataArchiveMagic odamagicSTT = 0x00545453;  /* "STT" */

typedef longword ODataArchiveID;
const ODataArchiveID odaID_UNDEF = 0xffffffff;

namespace ODataArchive {
/* Load reads a file of the stick (/MS/...) into a memory region of its own; New takes an
 * archive already in memory (region memID at oda). Delete forgets the archive (and frees the
 * region Load made). */
OStatus Load(char* path, ODataArchiveID* odaID);
OStatus New(MemoryRegionID memID, void* oda, ODataArchiveID* odaID);
OStatus Delete(ODataArchiveID odaID);

/* The index of the file of that name (and kind), or -1. */
int Find(ODataArchiveID odaID, char* name);
int Find(ODataArchiveID odaID, ODataArchiveMagic magic, char* name);

int GetNumFiles(ODataArchiveID odaID);
MemoryRegionID GetMemoryRegionID(ODataArchiveID odaID);
ODataArchiveMagic GetMagic(ODataArchiveID odaID, int index);
char* GetName(ODataArchiveID odaID, int index);
int GetSize(ODataArchiveID odaID, int index);
byte* GetData(ODataArchiveID odaID, int index);
int GetOffset(ODataArchiveID odaID, int index);

/* Copies GetSize(index) bytes from data over the file's bytes. */
OStatus SetData(ODataArchiveID odaID, int index, byte* data);
/* Writes the archive to a file of the stick. */
OStatus Save(ODataArchiveID odaID, char* path);
}  // namespace ODataArchive

#endif
