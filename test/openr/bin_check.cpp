// bin_check FILE.bin NAME SUBJECTS OBSERVERS: loads an object's .bin as the emulator's loader
// does (dlopen) and checks the host SDK's contract (openr_host/object_type.hpp): the ABI tag,
// the .ocf line, and the well-known entry giving an ObjectType for NAME with that many
// subjects and observers, which makes and deletes one object.
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "openr_host/ms_files.hpp"
#include "openr_host/object_type.hpp"

namespace {
int fail(const std::string& message) {
  std::fprintf(stderr, "FAIL: %s\n", message.c_str());
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) return fail("usage: bin_check FILE.bin NAME SUBJECTS OBSERVERS");
  const std::string file = argv[1], name = argv[2];
  const int subjects = std::atoi(argv[3]), observers = std::atoi(argv[4]);
  // As in the emulator, the runtime (libOPENR.so) is loaded before any object.
  openr_host::set_path_map(nullptr);
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) return fail("dlopen " + file + ": " + dlerror());
  const auto* abi = static_cast<const char*>(dlsym(handle, "openr_host_abi"));
  if (abi == nullptr) return fail(file + " has no openr_host_abi");
  if (std::strcmp(abi, OPENR_HOST_ABI) != 0) {
    return fail(file + " is for ABI '" + abi + "', the runtime is '" + OPENR_HOST_ABI + "'");
  }
  const auto* ocf = static_cast<const char*>(dlsym(handle, "openr_host_ocf"));
  if (ocf == nullptr) return fail(file + " has no openr_host_ocf");
  const auto entry = reinterpret_cast<openr_host::ObjectTypeEntry>(dlsym(handle, "openr_host_object_type"));
  if (entry == nullptr) return fail(file + " has no openr_host_object_type");
  const openr_host::ObjectType* type = entry();
  if (type == nullptr) return fail("openr_host_object_type() returned null");
  if (name != type->name) return fail(std::string("the object is ") + type->name + ", expected " + name);
  if (type->subjects != subjects || type->observers != observers) {
    return fail("the object has " + std::to_string(type->subjects) + " subject(s) and " +
                std::to_string(type->observers) + " observer(s)");
  }
  OObject* object = type->make();
  if (object == nullptr) return fail("make() returned null");
  delete object;
  std::printf("ok: %s: abi %s, ocf '%s', %s: %d subject(s), %d observer(s), %d extra entries\n", file.c_str(),
              abi, ocf, type->name, type->subjects, type->observers, type->extras);
  return 0;
}
