// The memory stick: OBJECT.CFG's objects loaded with dlopen after checking each, CONNECT.CFG
// read and checked against them, /MS/ paths resolved in the tree as on its FAT file system,
// and the objects' fopen/open (mkbin links them with --wrap; ms_files.cpp) sent there.
#include "openr_host/memory_stick.hpp"

#include "openr_host/ms_files.hpp"

#include <dirent.h>
#include <dlfcn.h>
#include <elf.h>
#include <strings.h>
#include <unistd.h>
#include <zlib.h>

#include <link.h>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace openr_host {

namespace {

constexpr const char* kSystemServiceNames[] = {
    "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S",
    "OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S",
    "OVirtualRobotComm.Effector.OCommandVectorData.O",
    "OVirtualRobotAudioComm.Speaker.OSoundVectorData.O",
    "OVirtualRobotAudioComm.Mic.OSoundVectorData.S",
};
static_assert(std::size(kSystemServiceNames) == static_cast<std::size_t>(SystemService::kCount));

bool starts_with_nocase(const std::string& s, const char* prefix) {
  return strncasecmp(s.c_str(), prefix, std::strlen(prefix)) == 0;
}

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

std::vector<std::string> split(const std::string& s, char separator) {
  std::vector<std::string> fields;
  std::stringstream in(s);
  std::string field;
  while (std::getline(in, field, separator)) fields.push_back(field);
  return fields;
}

// "Object.Service.DataType.S|O": four non-empty dotted fields.
bool well_formed_service(const std::string& name) {
  const auto fields = split(name, '.');
  if (fields.size() != 4 || name.back() == '.') return false;
  for (const auto& f : fields) {
    if (f.empty()) return false;
  }
  return fields[3] == "S" || fields[3] == "O";
}

std::string data_type(const std::string& service) { return split(service, '.')[2]; }

std::string where(const std::string& file, int line) { return file + ":" + std::to_string(line) + ": "; }

// A line without its comment and surrounding blanks.
std::string clean(std::string line) {
  if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
  const auto first = line.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = line.find_last_not_of(" \t\r\n");
  return line.substr(first, last - first + 1);
}

// The name of the entry of `dir` that equals `name` ignoring case ("" if none).
std::string find_nocase(const std::string& dir, const std::string& name) {
  if (access((dir + "/" + name).c_str(), F_OK) == 0) return name;
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) return "";
  std::string found;
  while (const dirent* entry = readdir(d)) {
    if (strcasecmp(entry->d_name, name.c_str()) == 0) {
      found = entry->d_name;
      break;
    }
  }
  closedir(d);
  return found;
}

// ---- the objects' files ----

std::string g_root;
std::map<std::string, std::string> g_overlay;  // upper-cased /MS/ path -> host file

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// ---- an object's file ----

const char* machine_name(unsigned machine) {
  switch (machine) {
    case EM_386: return "32-bit x86";
    case EM_X86_64: return "x86-64";
    case EM_MIPS: return "MIPS (the ERS-7's own: Sony's SDK)";
    case EM_ARM: return "32-bit ARM";
    case EM_AARCH64: return "64-bit ARM";
    default: return "an unknown machine";
  }
}

struct ElfIdentity {
  unsigned char elf_class = 0, data = 0;
  unsigned type = 0, machine = 0;
};

bool read_identity(const unsigned char* bytes, std::size_t n, ElfIdentity* id) {
  if (n < EI_NIDENT + 4 || std::memcmp(bytes, ELFMAG, SELFMAG) != 0) return false;
  id->elf_class = bytes[EI_CLASS];
  id->data = bytes[EI_DATA];
  const bool little = id->data == ELFDATA2LSB;
  auto half = [&](std::size_t at) {
    return little ? unsigned(bytes[at] | bytes[at + 1] << 8) : unsigned(bytes[at] << 8 | bytes[at + 1]);
  };
  id->type = half(16);  // e_type and e_machine follow e_ident in both classes
  id->machine = half(18);
  return true;
}

const ElfIdentity& host_identity() {
  static const ElfIdentity identity = [] {
    ElfIdentity id;
    id.elf_class = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
    id.data = ELFDATA2LSB;
    id.type = ET_DYN;
    unsigned char bytes[64] = {};
    if (FILE* self = std::fopen("/proc/self/exe", "rb")) {
      const std::size_t n = std::fread(bytes, 1, sizeof bytes, self);
      std::fclose(self);
      ElfIdentity exe;
      if (read_identity(bytes, n, &exe)) id.data = exe.data, id.machine = exe.machine;
    }
    return id;
  }();
  return identity;
}

// The object's bytes, unzipped when gzipped; throws with `at` on a bad file.
std::vector<unsigned char> read_object(const std::string& path, const std::string& at) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw StickError(at + "no such object: " + path);
  std::vector<unsigned char> raw((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (raw.size() < 2 || raw[0] != 0x1f || raw[1] != 0x8b) return raw;
  std::vector<unsigned char> out;
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw StickError(at + "zlib: cannot start");
  z.next_in = raw.data();
  z.avail_in = static_cast<uInt>(raw.size());
  int status = Z_OK;
  unsigned char chunk[1 << 16];
  while (status == Z_OK) {
    z.next_out = chunk;
    z.avail_out = sizeof chunk;
    status = inflate(&z, Z_NO_FLUSH);
    out.insert(out.end(), chunk, chunk + (sizeof chunk - z.avail_out));
    if (status == Z_BUF_ERROR && z.avail_in == 0) break;  // the data ended early
  }
  inflateEnd(&z);
  if (status != Z_STREAM_END)
    throw StickError(at + path + " is gzipped but its data is corrupt or cut short");
  return out;
}

void check_elf(const std::vector<unsigned char>& bytes, const std::string& path, const std::string& at) {
  ElfIdentity id;
  if (!read_identity(bytes.data(), bytes.size(), &id))
    throw StickError(at + path + " is not an object (no ELF header): corrupt, or not made by mkbin");
  const ElfIdentity& host = host_identity();
  const int bits = id.elf_class == ELFCLASS64 ? 64 : id.elf_class == ELFCLASS32 ? 32 : 0;
  if (id.elf_class != host.elf_class || id.data != host.data ||
      (host.machine != 0 && id.machine != host.machine)) {
    throw StickError(at + path + " is built for another ABI: a " + std::to_string(bits) + "-bit " +
                     (id.data == ELFDATA2MSB ? "big-endian " : "") + "ELF for " + machine_name(id.machine) +
                     ", this emulator runs " + std::to_string(sizeof(void*) * 8) + "-bit " +
                     machine_name(host.machine) + " objects (build it with the host SDK's mkbin)");
  }
  if (id.type != ET_DYN)
    throw StickError(at + path + " is an ELF file but not a shared object: not made by the host SDK's mkbin");
}

// The value of a defined dynamic symbol naming a NUL-terminated string in the file (its
// bytes), "" when the symbol is defined but not a string in the file, nullopt when absent.
// Only for a file whose class and byte order are the host's (check_elf first).
std::optional<std::string> dynamic_symbol(const std::vector<unsigned char>& bytes, const char* wanted,
                                          bool want_string) {
  using Ehdr = ElfW(Ehdr);
  using Shdr = ElfW(Shdr);
  using Sym = ElfW(Sym);
  if (bytes.size() < sizeof(Ehdr)) return std::nullopt;
  Ehdr eh;
  std::memcpy(&eh, bytes.data(), sizeof eh);
  auto section = [&](std::size_t i, Shdr* sh) {
    const std::size_t at = eh.e_shoff + i * sizeof(Shdr);
    if (eh.e_shentsize != sizeof(Shdr) || i >= eh.e_shnum || at + sizeof(Shdr) > bytes.size()) return false;
    std::memcpy(sh, bytes.data() + at, sizeof *sh);
    return sh->sh_offset + sh->sh_size <= bytes.size() || sh->sh_type == SHT_NOBITS;
  };
  for (std::size_t i = 0; i < eh.e_shnum; ++i) {
    Shdr symtab, strtab;
    if (!section(i, &symtab) || symtab.sh_type != SHT_DYNSYM || !section(symtab.sh_link, &strtab)) continue;
    for (std::size_t k = 0; k + 1 <= symtab.sh_size / sizeof(Sym); ++k) {
      Sym sym;
      std::memcpy(&sym, bytes.data() + symtab.sh_offset + k * sizeof(Sym), sizeof sym);
      if (sym.st_shndx == SHN_UNDEF || sym.st_name >= strtab.sh_size) continue;
      const char* name = reinterpret_cast<const char*>(bytes.data() + strtab.sh_offset + sym.st_name);
      if (strnlen(name, strtab.sh_size - sym.st_name) == strtab.sh_size - sym.st_name) continue;
      if (std::strcmp(name, wanted) != 0) continue;
      if (!want_string) return std::string();
      Shdr holder;
      if (!section(sym.st_shndx, &holder) || holder.sh_type == SHT_NOBITS || sym.st_value < holder.sh_addr ||
          sym.st_value >= holder.sh_addr + holder.sh_size)
        return std::string();
      const std::size_t at = holder.sh_offset + (sym.st_value - holder.sh_addr);
      const std::size_t left = holder.sh_offset + holder.sh_size - at;
      const char* text = reinterpret_cast<const char*>(bytes.data() + at);
      return std::string(text, strnlen(text, left));
    }
  }
  return std::nullopt;
}

// A private copy of the object's bytes to dlopen (a gzipped object has no file of its own).
std::string write_temp(const std::vector<unsigned char>& bytes, const std::string& at) {
  const char* tmp = std::getenv("TMPDIR");
  std::string name =
      std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/klopfdog-object-XXXXXX.so";
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  const int fd = mkstemps(buffer.data(), 3);
  if (fd < 0) throw StickError(at + "cannot write a temporary file in " + name);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  close(fd);
  if (written != bytes.size()) {
    unlink(buffer.data());
    throw StickError(at + "cannot write a temporary file in " + name);
  }
  return buffer.data();
}

void check_type(const ObjectType& t, const std::string& path, const std::string& at) {
  auto bad = [&](const std::string& what) { throw StickError(at + path + ": " + what); };
  if (t.name == nullptr || *t.name == '\0' || t.make == nullptr || t.subject_at == nullptr ||
      t.observer_at == nullptr || t.subjects < 0 || t.observers < 0 || t.extras < 0)
    bad("its stub's object type is incomplete (not made by the host SDK's stubgen2?)");
  for (int s = 0; s < t.subjects; ++s) {
    const char* name = t.subject_services[s];
    if (name == nullptr || !well_formed_service(name) || !ends_with(name, ".S"))
      bad(std::string("subject service '") + (name ? name : "") + "' is not NAME.SUB.TYPE.S");
  }
  for (int o = 0; o < t.observers; ++o) {
    const char* name = t.observer_services[o];
    if (name == nullptr || !well_formed_service(name) || !ends_with(name, ".O"))
      bad(std::string("observer service '") + (name ? name : "") + "' is not NAME.OBS.TYPE.O");
  }
}

// A CONNECT.CFG line's two services, checked alone: a subject then an observer, both well
// formed, of one data type. `at` is the file:line for the error.
Wire parse_wire(const std::string& line, int number, const std::string& at) {
  std::istringstream words(line);
  Wire wire;
  wire.line = number;
  std::string extra;
  if (!(words >> wire.subject_name >> wire.observer_name) || (words >> extra))
    throw StickError(at + "expected two services, \"SUBJECT OBSERVER\": '" + line + "'");
  for (const std::string* name : {&wire.subject_name, &wire.observer_name}) {
    if (!well_formed_service(*name))
      throw StickError(at + "'" + *name + "' is not a service (OBJECT.NAME.DATATYPE.S or .O)");
  }
  if (!ends_with(wire.subject_name, ".S"))
    throw StickError(at + "the first service must be a subject (.S): '" + wire.subject_name + "'");
  if (!ends_with(wire.observer_name, ".O"))
    throw StickError(at + "the second service must be an observer (.O): '" + wire.observer_name + "'");
  if (data_type(wire.subject_name) != data_type(wire.observer_name)) {
    throw StickError(at + "data types differ: the subject sends " + data_type(wire.subject_name) +
                     ", the observer takes " + data_type(wire.observer_name));
  }
  return wire;
}

// An object type's subject (or observer) services.
int service_count(const ObjectType& type, bool subject) { return subject ? type.subjects : type.observers; }
const char* const* service_names(const ObjectType& type, bool subject) {
  return subject ? type.subject_services : type.observer_services;
}

// The end a service names: a system service or an object's; false when none has it.
bool find_end(const std::string& name, bool subject, const std::vector<const ObjectType*>& types,
              WireEnd* end) {
  for (int s = 0; s < static_cast<int>(SystemService::kCount); ++s) {
    if (name == kSystemServiceNames[s]) {
      end->system = static_cast<SystemService>(s);
      return true;
    }
  }
  for (std::size_t t = 0; t < types.size(); ++t) {
    const char* const* names = service_names(*types[t], subject);
    for (int i = 0; i < service_count(*types[t], subject); ++i) {
      if (name == names[i]) {
        end->object = static_cast<int>(t);
        end->service = i;
        return true;
      }
    }
  }
  return false;
}

// Why no end has the service: its object is a system object without it, an object on the
// stick without it, or no object at all.
[[noreturn]] void refuse_unknown_service(const std::string& name, bool subject,
                                         const std::vector<const ObjectType*>& types, const std::string& at) {
  const std::string object = split(name, '.')[0];
  if (object == "OVirtualRobotComm" || object == "OVirtualRobotAudioComm")
    throw StickError(at + object + " has no service " + name);
  for (const ObjectType* type : types) {
    const char* const* names = service_names(*type, subject);
    for (int i = 0; i < service_count(*type, subject); ++i) {
      if (split(names[i], '.')[0] == object)
        throw StickError(at + "unknown service " + name + ": no object on the stick declares it");
    }
  }
  throw StickError(at + "unknown object " + object + " in " + name +
                   ": no object on the stick has it (OBJECT.CFG), and it is no system object");
}

void resolve_end(const std::string& name, bool subject, const std::vector<const ObjectType*>& types,
                 const std::string& at, WireEnd* end) {
  if (!find_end(name, subject, types, end)) refuse_unknown_service(name, subject, types, at);
}

}  // namespace

const char* system_service_name(SystemService service) {
  return kSystemServiceNames[static_cast<std::size_t>(service)];
}

std::vector<Wire> read_connect_cfg(const std::string& path, const std::vector<const ObjectType*>& types) {
  std::ifstream file(path);
  if (!file) throw StickError(path + ": cannot read");
  std::vector<Wire> wires;
  std::string text;
  int number = 0;
  while (std::getline(file, text)) {
    ++number;
    const std::string line = clean(text);
    if (line.empty()) continue;
    const std::string at = where(path, number);
    Wire wire = parse_wire(line, number, at);
    resolve_end(wire.subject_name, true, types, at, &wire.subject);
    resolve_end(wire.observer_name, false, types, at, &wire.observer);
    if (wire.subject.is_system() && wire.observer.is_system())
      throw StickError(at + "both ends are system services");
    for (const Wire& w : wires) {
      if (w.subject_name == wire.subject_name && w.observer_name == wire.observer_name)
        throw StickError(at + "the same connection as line " + std::to_string(w.line));
    }
    wires.push_back(wire);
  }
  return wires;
}

std::string resolve_ms_path(const std::string& root, const std::string& ms_path) {
  if (!starts_with_nocase(ms_path, "/MS/") && strcasecmp(ms_path.c_str(), "/MS") != 0) return ms_path;
  std::string host = root;
  bool exists = true;
  for (const std::string& part : split(ms_path.substr(3), '/')) {
    if (part.empty() || part == ".") continue;
    const std::string found = exists ? find_nocase(host, part) : "";
    exists = !found.empty();
    host += "/" + (exists ? found : part);
  }
  return host;
}

namespace {
bool stick_path_map(const char* path, char* out, std::size_t size) {
  if (path == nullptr || !starts_with_nocase(path, "/MS/")) return false;
  const std::string host = map_object_path(path);
  if (host.size() + 1 > size) return false;
  std::memcpy(out, host.c_str(), host.size() + 1);
  return true;
}
}  // namespace

void set_file_root(const std::string& root) {
  g_root = root;
  set_path_map(root.empty() && g_overlay.empty() ? nullptr : stick_path_map);
}
void set_file_overlay(const std::string& ms_path, const std::string& host_path) {
  g_overlay[upper(ms_path)] = host_path;
  set_path_map(stick_path_map);
}
void clear_file_overlay() {
  g_overlay.clear();
  set_file_root(g_root);
}

std::string map_object_path(const char* path) {
  if (path == nullptr) return "";
  const std::string p = path;
  if (!starts_with_nocase(p, "/MS/")) return p;
  if (const auto it = g_overlay.find(upper(p)); it != g_overlay.end()) return it->second;
  if (g_root.empty()) return p;
  return resolve_ms_path(g_root, p);
}

namespace {

// An OBJECT.CFG line's object, checked before it is loaded: an ELF shared object of the
// host's ABI, tagged by the host SDK's mkbin, with the stub's well-known entry.
void check_object(const std::vector<unsigned char>& bytes, const std::string& line, const std::string& at) {
  check_elf(bytes, line, at);
  const auto tag = dynamic_symbol(bytes, "openr_host_abi", true);
  if (!tag)
    throw StickError(at + line + " has no ABI tag (openr_host_abi): not linked by the host SDK's mkbin");
  if (*tag != OPENR_HOST_ABI) {
    throw StickError(at + line + " is built for another ABI: '" + *tag + "', this emulator runs '" +
                     OPENR_HOST_ABI + "' objects (rebuild it with this host SDK)");
  }
  if (!dynamic_symbol(bytes, "openr_host_object_type", false))
    throw StickError(at + line + " has no openr_host_object_type: its stub is not the host stubgen2's");
}

// dlopen of the object's bytes, from a private copy that is gone once it is mapped.
void* load_object(const std::vector<unsigned char>& bytes, const std::string& line, const std::string& at) {
  const std::string temp = write_temp(bytes, at);
  void* handle = dlopen(temp.c_str(), RTLD_NOW | RTLD_LOCAL);
  unlink(temp.c_str());  // the mapping stays; nothing is left behind
  if (handle == nullptr) {
    const char* error = dlerror();
    throw StickError(at + line + " does not load: " + (error != nullptr ? error : "dlopen failed"));
  }
  return handle;
}

// The object type a loaded object's stub gives, checked.
const ObjectType& object_type_of(void* handle, const std::string& line, const std::string& at) {
  auto entry = reinterpret_cast<ObjectTypeEntry>(dlsym(handle, "openr_host_object_type"));
  if (entry == nullptr)
    throw StickError(at + line + " has no openr_host_object_type: its stub is not the host stubgen2's");
  const ObjectType* type = entry();
  if (type == nullptr) throw StickError(at + line + ": openr_host_object_type gives no object type");
  check_type(*type, line, at);
  return *type;
}

// Service s of an object type, its subjects first and then its observers.
const char* service_at(const ObjectType& type, int s) {
  return s < type.subjects ? type.subject_services[s] : type.observer_services[s - type.subjects];
}

// No two objects on a stick declare the same service.
void check_services_unique(const ObjectType& type, const std::vector<const ObjectType*>& loaded,
                           const std::vector<std::string>& paths, const std::string& line,
                           const std::string& at) {
  for (std::size_t t = 0; t < loaded.size(); ++t) {
    const ObjectType& other = *loaded[t];
    for (int s = 0; s < type.subjects + type.observers; ++s) {
      const char* name = service_at(type, s);
      for (int k = 0; k < other.subjects + other.observers; ++k) {
        if (std::strcmp(name, service_at(other, k)) == 0)
          throw StickError(at + line + " declares service " + name + ", as " + paths[t] + " does");
      }
    }
  }
}

}  // namespace

void MemoryStick::load(const std::string& line, const std::string& at) {
  if (line.find_first_of(" \t") != std::string::npos || !starts_with_nocase(line, "/MS/") ||
      ends_with(line, "/"))
    throw StickError(at + "expected one object path under /MS/ a line: '" + line + "'");
  const std::vector<unsigned char> bytes = read_object(resolve_ms_path(dir_, line), at);
  check_object(bytes, line, at);
  void* handle = load_object(bytes, line, at);
  handles_.push_back(handle);
  const ObjectType& type = object_type_of(handle, line, at);
  check_services_unique(type, types_, paths_, line, at);
  types_.push_back(&type);
  paths_.push_back(line);
}

MemoryStick::MemoryStick(const std::string& dir) : dir_(dir) {
  if (find_nocase(dir, "OPEN-R").empty()) throw StickError(dir + ": no OPEN-R directory: not a memory stick");
  const std::string object_cfg = resolve_ms_path(dir, "/MS/OPEN-R/MW/CONF/OBJECT.CFG");
  connect_cfg_ = resolve_ms_path(dir, "/MS/OPEN-R/MW/CONF/CONNECT.CFG");
  std::ifstream file(object_cfg);
  if (!file) throw StickError(object_cfg + ": cannot read (every stick lists its objects there)");
  std::string text;
  int number = 0;
  try {
    while (std::getline(file, text)) {
      ++number;
      const std::string line = clean(text);
      if (!line.empty()) load(line, where(object_cfg, number));
    }
    if (types_.empty()) throw StickError(object_cfg + ": lists no objects");
    read_connect_cfg(connect_cfg_, types_);
  } catch (...) {
    for (void* handle : handles_) dlclose(handle);
    handles_.clear();
    throw;
  }
  set_file_root(dir);
}

MemoryStick::~MemoryStick() {
  if (g_root == dir_) set_file_root("");
  for (auto it = handles_.rbegin(); it != handles_.rend(); ++it) dlclose(*it);
}

}  // namespace openr_host
