// ODataArchive (OPENR/ODataArchive.h): the SDK's .ODA archives, read in the layout the
// ERS-7's archives have (all little-endian):
//   header, 64 bytes: magic "ODAR", version, number of files, entry size (144), 48 reserved
//   one entry per file, 144 bytes: magic (WAVE, MIDI, ...), name (128 bytes, NUL-padded),
//     offset of the data from the archive's start, size in bytes, 4 reserved
// Load reads the file from the stick (through the runtime's /MS/ path map) into a memory
// region of the runtime; New takes the object's own memory. Every call checks the archive's
// id and the index; a bad one answers oFAIL, -1, 0 or odamagicUNDEF.
// Also here: Prologue (ObjectEntryTable.h), which the host's objects never call.
#include <OPENR/ODataArchive.h>
#include <ObjectEntryTable.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <vector>

#include "internal.hpp"
#include "openr_host/ms_files.hpp"

extern "C" void Prologue(InitInfo*) {}

namespace {

constexpr std::size_t kHeaderBytes = 64;
constexpr std::size_t kEntryBytes = 144;
constexpr std::size_t kNameBytes = 128;

struct Archive {
  bool used = false;
  bool loaded = false;  // Load made the region (Delete frees it)
  MemoryRegionID region = 0;
  byte* base = nullptr;
  std::size_t size = 0;  // 0: unknown (New)
};

std::mutex archives_mutex;
std::vector<Archive> archives;  // indexed by ODataArchiveID

longword word_at(const byte* at) {
  return static_cast<longword>(at[0]) | static_cast<longword>(at[1]) << 8 |
         static_cast<longword>(at[2]) << 16 | static_cast<longword>(at[3]) << 24;
}

// The archive of this id, or nullptr.
const Archive* find(ODataArchiveID id) {
  std::lock_guard<std::mutex> lock(archives_mutex);
  if (id >= archives.size() || !archives[id].used) return nullptr;
  return &archives[id];
}

int files(const Archive& a) { return static_cast<int>(word_at(a.base + 8)); }

// The entry of file `index`, or nullptr.
const byte* entry(ODataArchiveID id, int index) {
  const Archive* a = find(id);
  if (a == nullptr || index < 0 || index >= files(*a)) return nullptr;
  return a->base + kHeaderBytes + static_cast<std::size_t>(index) * kEntryBytes;
}

// A well-formed archive of `size` bytes (0: not known, only the header is checked).
bool well_formed(const byte* base, std::size_t size) {
  if (size != 0 && size < kHeaderBytes) return false;
  if (word_at(base) != odamagicODAR || word_at(base + 12) != kEntryBytes) return false;
  if (size == 0) return true;
  const std::size_t count = word_at(base + 8);
  if (count > (size - kHeaderBytes) / kEntryBytes) return false;
  for (std::size_t i = 0; i < count; ++i) {
    const byte* e = base + kHeaderBytes + i * kEntryBytes;
    const std::size_t offset = word_at(e + 4 + kNameBytes), bytes = word_at(e + 8 + kNameBytes);
    if (offset > size || bytes > size - offset) return false;
  }
  return true;
}

ODataArchiveID add(const Archive& archive) {
  std::lock_guard<std::mutex> lock(archives_mutex);
  for (std::size_t i = 0; i < archives.size(); ++i) {
    if (!archives[i].used) {
      archives[i] = archive;
      return static_cast<ODataArchiveID>(i);
    }
  }
  archives.push_back(archive);
  return static_cast<ODataArchiveID>(archives.size() - 1);
}

bool same_name(const byte* e, const char* name) {
  const char* stored = reinterpret_cast<const char*>(e + 4);
  return name != nullptr && std::strncmp(stored, name, kNameBytes) == 0;
}

}  // namespace

namespace ODataArchive {

OStatus Load(char* path, ODataArchiveID* odaID) {
  if (path == nullptr || odaID == nullptr) return oFAIL;
  std::FILE* file = __wrap_fopen(path, "rb");
  if (file == nullptr) return oFAIL;
  std::vector<byte> bytes;
  byte chunk[4096];
  std::size_t got = 0;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) bytes.insert(bytes.end(), chunk, chunk + got);
  std::fclose(file);
  if (bytes.empty() || !well_formed(bytes.data(), bytes.size())) return oFAIL;
  openr_host::Runtime* runtime = openr_host::Runtime::current();
  if (runtime == nullptr) return oFAIL;
  openr_host::Impl& impl = runtime->impl();
  Archive archive;
  archive.used = archive.loaded = true;
  archive.region = impl.allocate(bytes.size());
  archive.base = impl.memory[archive.region].get();
  archive.size = bytes.size();
  std::memcpy(archive.base, bytes.data(), bytes.size());
  *odaID = add(archive);
  return oSUCCESS;
}

OStatus New(MemoryRegionID memID, void* oda, ODataArchiveID* odaID) {
  if (oda == nullptr || odaID == nullptr || !well_formed(static_cast<byte*>(oda), 0)) return oFAIL;
  Archive archive;
  archive.used = true;
  archive.region = memID;
  archive.base = static_cast<byte*>(oda);
  *odaID = add(archive);
  return oSUCCESS;
}

OStatus Delete(ODataArchiveID odaID) {
  Archive gone;
  {
    std::lock_guard<std::mutex> lock(archives_mutex);
    if (odaID >= archives.size() || !archives[odaID].used) return oFAIL;
    gone = archives[odaID];
    archives[odaID] = Archive();
  }
  openr_host::Runtime* runtime = openr_host::Runtime::current();
  if (gone.loaded && runtime != nullptr) runtime->impl().release(gone.region);
  return oSUCCESS;
}

int Find(ODataArchiveID odaID, char* name) { return Find(odaID, odamagicUNDEF, name); }

// odamagicUNDEF: any kind; odamagicOSND: any sound (WAVE or MIDI).
int Find(ODataArchiveID odaID, ODataArchiveMagic magic, char* name) {
  const int count = GetNumFiles(odaID);
  for (int i = 0; i < count; ++i) {
    const byte* e = entry(odaID, i);
    const ODataArchiveMagic kind = word_at(e);
    const bool kind_matches = magic == odamagicUNDEF || kind == magic ||
                              (magic == odamagicOSND && (kind == odamagicWAVE || kind == odamagicMIDI));
    if (kind_matches && same_name(e, name)) return i;
  }
  return -1;
}

int GetNumFiles(ODataArchiveID odaID) {
  const Archive* a = find(odaID);
  return a == nullptr ? -1 : files(*a);
}

MemoryRegionID GetMemoryRegionID(ODataArchiveID odaID) {
  const Archive* a = find(odaID);
  return a == nullptr ? static_cast<MemoryRegionID>(-1) : a->region;
}

ODataArchiveMagic GetMagic(ODataArchiveID odaID, int index) {
  const byte* e = entry(odaID, index);
  return e == nullptr ? odamagicUNDEF : word_at(e);
}

char* GetName(ODataArchiveID odaID, int index) {
  const byte* e = entry(odaID, index);
  return e == nullptr ? nullptr : reinterpret_cast<char*>(const_cast<byte*>(e + 4));
}

int GetSize(ODataArchiveID odaID, int index) {
  const byte* e = entry(odaID, index);
  return e == nullptr ? -1 : static_cast<int>(word_at(e + 8 + kNameBytes));
}

int GetOffset(ODataArchiveID odaID, int index) {
  const byte* e = entry(odaID, index);
  return e == nullptr ? -1 : static_cast<int>(word_at(e + 4 + kNameBytes));
}

byte* GetData(ODataArchiveID odaID, int index) {
  const Archive* a = find(odaID);
  const int offset = GetOffset(odaID, index);
  return a == nullptr || offset < 0 ? nullptr : a->base + offset;
}

OStatus SetData(ODataArchiveID odaID, int index, byte* data) {
  byte* to = GetData(odaID, index);
  if (to == nullptr || data == nullptr) return oFAIL;
  std::memmove(to, data, static_cast<std::size_t>(GetSize(odaID, index)));
  return oSUCCESS;
}

// The archive's bytes: the header, the entries and every file's data, up to its end.
OStatus Save(ODataArchiveID odaID, char* path) {
  const Archive* a = find(odaID);
  if (a == nullptr || path == nullptr) return oFAIL;
  std::size_t end = kHeaderBytes + static_cast<std::size_t>(files(*a)) * kEntryBytes;
  for (int i = 0; i < files(*a); ++i) {
    end = std::max(
        end, static_cast<std::size_t>(GetOffset(odaID, i)) + static_cast<std::size_t>(GetSize(odaID, i)));
  }
  std::FILE* file = __wrap_fopen(path, "wb");
  if (file == nullptr) return oFAIL;
  const bool written = std::fwrite(a->base, 1, end, file) == end;
  return std::fclose(file) == 0 && written ? oSUCCESS : oFAIL;
}

}  // namespace ODataArchive
