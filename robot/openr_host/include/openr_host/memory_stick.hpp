// Host only: a memory-stick tree as the ERS-7 boots it. OBJECT.CFG lists the objects
// (one /MS/... path a line), each an ELF shared object made by the host SDK's mkbin,
// gzipped or not; CONNECT.CFG wires their services to each other and to the robot's
// system objects. Paths under /MS/ resolve inside the tree case-insensitively, as on
// the stick's FAT file system, and the files an object opens under /MS/ are read from
// there too (mkbin links objects with --wrap=fopen,--wrap=open; src/memory_stick.cpp).
//
// Everything is checked before any object runs: a bad stick throws StickError naming
// the file and the line.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "openr_host/object_type.hpp"

namespace openr_host {

class StickError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One end of a CONNECT.CFG line: a system service, or service `service` of object type `object`.
enum class SystemService { kSensor, kImage, kEffector, kSpeaker, kMic, kCount };
const char* system_service_name(SystemService service);

struct WireEnd {
  SystemService system = SystemService::kCount;  // kCount: an object's service
  int object = -1;                               // index into the types given to read_connect_cfg
  int service = -1;                              // the object's subject or observer index
  bool is_system() const { return system != SystemService::kCount; }
};

struct Wire {
  WireEnd subject, observer;
  std::string subject_name, observer_name;
  int line = 0;
};

// Reads and checks CONNECT.CFG against the object types: every line is "SUBJECT OBSERVER"
// ('#' starts a comment), the subject ends in .S and the observer in .O, each names a
// service one of the objects declares or a system service, and their data types match.
std::vector<Wire> read_connect_cfg(const std::string& path, const std::vector<const ObjectType*>& types);

// Where an /MS/ path lies in the tree rooted at `root` (found case-insensitively, component
// by component; components that do not exist yet are kept as given). Any other path is
// returned as it is.
std::string resolve_ms_path(const std::string& root, const std::string& ms_path);

// The stick the objects' fopen/open see: /MS/... resolves inside `root` ("" : no stick,
// /MS/ paths stay as they are), except the single files of the overlay.
void set_file_root(const std::string& root);
void set_file_overlay(const std::string& ms_path, const std::string& host_path);
void clear_file_overlay();
std::string map_object_path(const char* path);  // what an object's fopen(path) opens

class MemoryStick {
 public:
  // Loads and checks every object of DIR/OPEN-R/MW/CONF/OBJECT.CFG and checks CONNECT.CFG
  // against them; makes DIR the objects' /MS/.
  explicit MemoryStick(const std::string& dir);
  ~MemoryStick();
  MemoryStick(const MemoryStick&) = delete;
  MemoryStick& operator=(const MemoryStick&) = delete;

  const std::string& dir() const { return dir_; }
  const std::string& connect_cfg() const { return connect_cfg_; }
  const std::vector<const ObjectType*>& types() const { return types_; }
  const std::vector<std::string>& object_paths() const { return paths_; }  // OBJECT.CFG's, in order

 private:
  void load(const std::string& line, const std::string& at);  // one OBJECT.CFG line's object, checked

  std::string dir_;
  std::string connect_cfg_;
  std::vector<const ObjectType*> types_;
  std::vector<std::string> paths_;
  std::vector<void*> handles_;
};

}  // namespace openr_host
