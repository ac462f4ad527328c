// The stand-in's object communication: OObject (RCRegion is in sdk_classes.cpp),
// and the system log (the camera's OFbkImage is in camera.cpp, the robot design in
// robot_design.cpp).
#include <OPENR/OFbkImage.h>
#include <OPENR/OObject.h>
#include <OPENR/OSyslog.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "internal.hpp"

// RCRegion and OSystemEvent: sdk_classes.cpp.

// ---- OObject ----

OObject::OObject() = default;
OObject::~OObject() = default;
void OObject::Init(const OSystemEvent& event) { DoInit(event); }
void OObject::Start(const OSystemEvent& event) { DoStart(event); }
void OObject::Stop(const OSystemEvent& event) { DoStop(event); }
void OObject::Destroy(const OSystemEvent& event) { DoDestroy(event); }
OStatus OObject::DoInit(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoStart(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoStop(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoDestroy(const OSystemEvent&) { return oSUCCESS; }

OStatus OObject::RegisterServiceEntry(const OServiceEntry&, const char* name) {
  openr_host::Runtime* runtime = openr_host::Runtime::current();
  if (runtime == nullptr) return oFAIL;
  auto& impl = runtime->impl();
  const int index = impl.object_of(myOID_);
  if (index < 0) return oINVALID_OID;
  impl.objects[static_cast<std::size_t>(index)].registered.emplace_back(name);
  return oSUCCESS;
}

// OSubject, OObserver and their events: connections.cpp.

// ---- the system log ----
// On standard output, each line begun with the name of the object that printed it
// ("[KlopfBody] ..."); what the runtime itself prints has no name.

namespace {
bool g_runtime_line_start = true;

void put(const char* text) {
  openr_host::Runtime* runtime = openr_host::Runtime::current();
  if (runtime != nullptr && !runtime->print_log()) return;
  openr_host::ObjectRecord* record = nullptr;
  if (runtime != nullptr) {
    openr_host::Impl& impl = runtime->impl();
    if (impl.calling >= 0 && impl.calling < static_cast<int>(impl.objects.size()))
      record = &impl.objects[static_cast<std::size_t>(impl.calling)];
  }
  bool& line_start = record != nullptr ? record->line_start : g_runtime_line_start;
  bool flush = false;
  for (const char* c = text; *c != '\0'; ++c) {
    if (line_start && record != nullptr) std::printf("[%s] ", record->type->name);
    line_start = *c == '\n';
    flush |= line_start;
    std::fputc(*c, stdout);
  }
  if (flush) std::fflush(stdout);  // whole lines go out at once: a test may be reading them
}

OStatus vlog(const char* tag, const char* format, va_list args, bool newline) {
  char text[1024];
  std::vsnprintf(text, sizeof text, format, args);
  put(tag);
  put(text);
  if (newline) put("\n");
  return oSUCCESS;
}
}  // namespace

OStatus osysprint(const char* format, ...) {
  va_list args;
  va_start(args, format);
  const OStatus status = vlog("", format, args, false);
  va_end(args);
  return status;
}

OStatus osyslog(OSyslogPriority priority, const char* format, ...) {
  static const char* const kTag[] = {"[syslog] ", "[syslog error] ", "[syslog warning] ", "[syslog info] "};
  const bool debug = priority == osyslogDEBUG || priority == osyslogDEBUG_NO_NEWLINE;
  va_list args;
  va_start(args, format);
  const OStatus status = vlog(debug ? "" : kTag[priority >= 1 && priority <= 3 ? priority : 0], format, args,
                              priority != osyslogDEBUG_NO_NEWLINE);
  va_end(args);
  return status;
}
