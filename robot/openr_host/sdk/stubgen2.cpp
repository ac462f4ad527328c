// stubgen2 of klopfdog's host OPEN-R SDK: reads an object's stub.cfg and writes, into the
// current directory, def.h, entry.h, <Name>Stub.h and <Name>Stub.cc, as the SDK's stubgen2
// does. def.h and entry.h carry the SDK's names and selector numbering (hooks 0-3, then
// Control and Ready per subject, Connect and Notify per observer, then the Extra entries);
// the stub hands the object's entry points to the host runtime as an openr_host::ObjectType
// (robot/openr_host/include/openr_host/object_type.hpp), and defines the weak well-known
// entry the emulator's loader finds with dlsym.
//
//   stubgen2 stub.cfg
//
// stub.cfg, one statement per line, read as Sony's stubgen2 reads it: carriage returns (CRLF
// files) are dropped, blanks and tabs around the words are ignored, "//" starts a comment and
// so does a line's first "#" (Sony's stubgen2 skips any line it does not know); blank lines
// are ignored:
//   ObjectName : Name
//   NumOfOSubject : N          (or NumOfSubject)
//   NumOfOObserver : N         (or NumOfObserver)
//   Service : "Name.Sub.DataType.S", ControlFn() | null, ReadyFn() | null
//   Service : "Name.Sub.DataType.O", ConnectFn() | null, NotifyFn() | null
//   Extra : Fn()
// Anything else is refused with file:line, and so is a count that does not match.
#include <cctype>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Service {
  std::string name;    // "Obj.Sub.Type.S", without the quotes
  std::string sub;     // the second field: def.h's sbj<Sub> / obs<Sub>
  std::string first;   // Control (subject) or Connect (observer) member; "" for null
  std::string second;  // Ready (subject) or Notify (observer) member; "" for null
};

struct Config {
  std::string object;
  int object_line = 0;
  int declared_subjects = -1, subjects_line = 0;
  int declared_observers = -1, observers_line = 0;
  std::vector<Service> subjects, observers;
  std::vector<std::string> extras;
};

struct Refused {
  std::string message;
};

std::string trim(const std::string& text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

bool identifier(const std::string& text) {
  if (text.empty() || std::isdigit(static_cast<unsigned char>(text[0]))) return false;
  for (char c : text) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

// "Fn()" (spaces allowed before the parentheses) gives Fn; "null" gives "" when allowed.
std::string function_name(const std::string& field, bool null_allowed, const std::string& what) {
  const std::string text = trim(field);
  if (text == "null") {
    if (null_allowed) return "";
    throw Refused{what + ": null is not allowed here"};
  }
  if (text.size() < 2 || text.compare(text.size() - 2, 2, "()") != 0) {
    throw Refused{what + ": '" + text + "' is neither null nor a member function name followed by ()"};
  }
  const std::string name = trim(text.substr(0, text.size() - 2));
  if (!identifier(name)) throw Refused{what + ": '" + name + "' is not a C++ identifier"};
  return name;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(text);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!text.empty() && text.back() == separator) fields.push_back("");
  return fields;
}

int count_value(const std::string& value, const std::string& key) {
  if (value.empty() || value.size() > 4) throw Refused{key + ": expected a count, got '" + value + "'"};
  for (char c : value) {
    if (!std::isdigit(static_cast<unsigned char>(c)))
      throw Refused{key + ": expected a count, got '" + value + "'"};
  }
  return std::stoi(value);
}

// The line without its carriage returns, its comment ("//" outside the quoted service name to
// the end, or a line begun with "#") and blanks.
std::string strip_comment(const std::string& raw) {
  std::string line;
  for (char c : raw) {
    if (c != '\r') line += c;
  }
  if (trim(line).starts_with('#')) return "";
  bool quoted = false;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (!quoted && line[i] == '/' && line[i + 1] == '/') {
      line.erase(i);
      break;
    }
  }
  return trim(line);
}

// "Object.Sub.DataType.S|O" in double quotes: the service's name and its Sub field.
Service service_name(const std::string& field) {
  const std::string quoted_name = trim(field);
  if (quoted_name.size() < 3 || quoted_name.front() != '"' || quoted_name.back() != '"') {
    throw Refused{"Service: the service name must be in double quotes"};
  }
  Service service;
  service.name = quoted_name.substr(1, quoted_name.size() - 2);
  const std::vector<std::string> parts = split(service.name, '.');
  if (parts.size() != 4) {
    throw Refused{"Service: '" + service.name + "' is not Object.Sub.DataType.S or .O (4 fields)"};
  }
  for (const std::string& part : parts) {
    if (!identifier(part))
      throw Refused{"Service: '" + service.name + "' has an empty or non-identifier field"};
  }
  if (parts[3] != "S" && parts[3] != "O") {
    throw Refused{"Service: '" + service.name + "' ends neither in .S (subject) nor .O (observer)"};
  }
  service.sub = parts[1];
  return service;
}

// Service : "Name.Sub.DataType.S|O", function, function
void parse_service(const std::string& value, Config& config) {
  const std::vector<std::string> fields = split(value, ',');
  if (fields.size() != 3) {
    throw Refused{"Service: expected \"Object.Sub.DataType.S|O\", function, function; got " +
                  std::to_string(fields.size()) + " field(s)"};
  }
  Service service = service_name(fields[0]);
  const bool subject = service.name.back() == 'S';
  service.first =
      function_name(fields[1], true, subject ? "Service: control function" : "Service: connect function");
  service.second =
      function_name(fields[2], true, subject ? "Service: ready function" : "Service: notify function");
  std::vector<Service>& list = subject ? config.subjects : config.observers;
  for (const Service& other : list) {
    if (other.name == service.name) throw Refused{"Service: '" + service.name + "' given twice"};
    if (other.sub == service.sub) {
      throw Refused{std::string("Service: ") + (subject ? "sbj" : "obs") + service.sub +
                    " would be defined twice"};
    }
  }
  list.push_back(service);
}

// NumOfOSubject or NumOfOObserver: a count, given once.
void parse_count(const std::string& key, const std::string& value, int number, int& declared, int& line) {
  if (declared >= 0) throw Refused{key + " given twice"};
  declared = count_value(value, key);
  line = number;
}

void parse_line(const std::string& raw, int number, Config& config) {
  const std::string line = strip_comment(raw);
  if (line.empty()) return;
  const std::size_t colon = line.find(':');
  if (colon == std::string::npos) throw Refused{"expected 'Key : value', got '" + line + "'"};
  const std::string key = trim(line.substr(0, colon));
  const std::string value = trim(line.substr(colon + 1));
  if (key == "ObjectName") {
    if (!config.object.empty())
      throw Refused{"ObjectName given twice (first on line " + std::to_string(config.object_line) + ")"};
    if (!identifier(value)) throw Refused{"ObjectName: '" + value + "' is not a C++ class name"};
    config.object = value;
    config.object_line = number;
  } else if (key == "NumOfOSubject" || key == "NumOfSubject") {
    parse_count(key, value, number, config.declared_subjects, config.subjects_line);
  } else if (key == "NumOfOObserver" || key == "NumOfObserver") {
    parse_count(key, value, number, config.declared_observers, config.observers_line);
  } else if (key == "Service") {
    parse_service(value, config);
  } else if (key == "Extra") {
    const std::string name = function_name(value, false, "Extra");
    for (const std::string& other : config.extras) {
      if (other == name) throw Refused{"Extra: " + name + "() given twice"};
    }
    config.extras.push_back(name);
  } else {
    throw Refused{"unknown key '" + key + "' (ObjectName, NumOfOSubject, NumOfOObserver, Service, Extra)"};
  }
}

void check(const Config& config, const std::string& file) {
  auto at = [&](int line) { return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": "; };
  if (config.object.empty()) throw Refused{file + ": no ObjectName"};
  if (config.declared_subjects < 0) throw Refused{file + ": no NumOfOSubject"};
  if (config.declared_observers < 0) throw Refused{file + ": no NumOfOObserver"};
  if (config.declared_subjects == 0)
    throw Refused{at(config.subjects_line) + "at least one subject service is needed"};
  if (config.declared_observers == 0) {
    throw Refused{at(config.observers_line) + "at least one observer service is needed"};
  }
  if (static_cast<std::size_t>(config.declared_subjects) != config.subjects.size()) {
    throw Refused{at(config.subjects_line) + "NumOfOSubject is " + std::to_string(config.declared_subjects) +
                  " but " + std::to_string(config.subjects.size()) + " subject service(s) (.S) are listed"};
  }
  if (static_cast<std::size_t>(config.declared_observers) != config.observers.size()) {
    throw Refused{at(config.observers_line) + "NumOfOObserver is " +
                  std::to_string(config.declared_observers) + " but " +
                  std::to_string(config.observers.size()) + " observer service(s) (.O) are listed"};
  }
}

std::string list(int from, std::size_t count) {
  std::string out;
  for (std::size_t i = 0; i < count; ++i) out += (i ? ", " : "") + std::to_string(from + static_cast<int>(i));
  return out;
}

std::string def_h(const Config& c) {
  std::ostringstream out;
  out << "// def.h of " << c.object << ", written by klopfdog's host stubgen2 from stub.cfg.\n"
      << "#ifndef _def_h_DEFINED\n#define _def_h_DEFINED\n\n"
      << "const char* const objectName = \"" << c.object << "\";\n\n"
      << "const int numOfSubject = " << c.subjects.size() << ";\n"
      << "const int numOfObserver = " << c.observers.size() << ";\n\n"
      << "const char* const subjectService[numOfSubject] = {\n";
  for (const Service& s : c.subjects) out << "    \"" << s.name << "\",\n";
  out << "};\n\nconst char* const observerService[numOfObserver] = {\n";
  for (const Service& s : c.observers) out << "    \"" << s.name << "\",\n";
  out << "};\n\n";
  for (std::size_t i = 0; i < c.subjects.size(); ++i)
    out << "const int sbj" << c.subjects[i].sub << " = " << i << ";\n";
  out << "\n";
  for (std::size_t i = 0; i < c.observers.size(); ++i) {
    out << "const int obs" << c.observers[i].sub << " = " << i << ";\n";
  }
  out << "\n#endif  // _def_h_DEFINED\n";
  return out.str();
}

int first_extra(const Config& c) { return 4 + 2 * static_cast<int>(c.subjects.size() + c.observers.size()); }

std::string extra_selectors(const Config& c) {
  return c.extras.empty() ? std::string("UNDEF") : list(first_extra(c), c.extras.size());
}

std::string entry_h(const Config& c) {
  const std::size_t ns = c.subjects.size(), no = c.observers.size();
  const int control = 4, ready = control + static_cast<int>(ns), connect = ready + static_cast<int>(ns),
            notify = connect + static_cast<int>(no);
  std::ostringstream out;
  out << "// entry.h of " << c.object
      << ", written by klopfdog's host stubgen2 from stub.cfg: the selectors.\n"
      << "#ifndef _entry_h_DEFINED\n#define _entry_h_DEFINED\n\n"
      << "#include <Types.h>\n\n#include \"def.h\"\n\n"
      << "const int numOfHook = 4;\n\n"
      << "const Selector Entry_Hook[numOfHook] = {0, 1, 2, 3};\n"
      << "const Selector Entry_Control[numOfSubject] = {" << list(control, ns) << "};\n"
      << "const Selector Entry_Ready[numOfSubject] = {" << list(ready, ns) << "};\n"
      << "const Selector Entry_Connect[numOfObserver] = {" << list(connect, no) << "};\n"
      << "const Selector Entry_Notify[numOfObserver] = {" << list(notify, no) << "};\n\n"
      << "// numOfHook + 2 * (numOfSubject + numOfObserver)\n"
      << "const longword numOfBasicEntries = " << first_extra(c) << ";\n\n"
      << "const Selector Extra_Entry[] = {" << extra_selectors(c) << "};\n";
  for (std::size_t i = 0; i < c.extras.size(); ++i)
    out << "const int entry" << c.extras[i] << " = " << i << ";\n";
  out << "\n#endif  // _entry_h_DEFINED\n";
  return out.str();
}

std::string stub_h(const Config& c) {
  std::ostringstream out;
  out << "// " << c.object << "Stub.h, written by klopfdog's host stubgen2: " << c.object
      << " as the host runtime sees it.\n"
      << "#ifndef _stub_h_DEFINED\n#define _stub_h_DEFINED\n\n"
      << "#include <openr_host/object_type.hpp>\n\n"
      << "const openr_host::ObjectType& " << c.object << "_object_type();\n\n"
      << "#endif  // _stub_h_DEFINED\n";
  return out.str();
}

// One of the stub's entry tables (k<Type>[]), each entry a function that calls the
// object's member for that service, or 0 where stub.cfg says null.
struct EntryTable {
  const char* type;    // openr_host::ControlFn ...
  const char* prefix;  // the calling functions' names: <prefix>_<service>
  const char* event;   // the member's argument type
  const char* result;  // its result type
  bool first;          // the Control/Connect member, else the Ready/Notify one
};

void write_table(std::ostringstream& out, const std::string& object, const EntryTable& table,
                 const std::vector<Service>& services) {
  std::string entries;
  for (std::size_t i = 0; i < services.size(); ++i) {
    const std::string& fn = table.first ? services[i].first : services[i].second;
    if (fn.empty()) {
      entries += "0, ";
      continue;
    }
    const std::string name = std::string(table.prefix) + "_" + std::to_string(i);
    out << table.result << " " << name << "(OObject& o, const " << table.event << "& e) { "
        << (std::string(table.result) == "void" ? "" : "return ") << "static_cast<" << object << "&>(o)."
        << fn << "(e); }\n";
    entries += name + ", ";
  }
  out << "const openr_host::" << table.type << " k" << table.type << "[] = {" << entries << "};\n\n";
}

void write_extras(std::ostringstream& out, const Config& c) {
  std::string extras;
  for (std::size_t i = 0; i < c.extras.size(); ++i) {
    out << "void extra_" << i << "(OObject& o, void* msg) { static_cast<" << c.object << "&>(o)."
        << c.extras[i] << "(msg); }\n";
    extras += "extra_" + std::to_string(i) + ", ";
  }
  out << "const openr_host::ExtraFn kExtraFn[] = {" << (extras.empty() ? std::string("0") : extras)
      << "};\n\n";
}

std::string stub_cc(const Config& c) {
  const std::string& n = c.object;
  std::ostringstream out;
  out << "// " << n << "Stub.cc, written by klopfdog's host stubgen2 from stub.cfg: the entry points of " << n
      << "\n// for the host runtime, which calls them where Aperios would call the SDK's stub.\n"
      << "#include \"" << n << "Stub.h\"\n\n"
      << "#include \"" << n << ".h\"\n#include \"def.h\"\n#include \"entry.h\"\n\n"
      << "namespace {\n\n"
      << "OObject* make() { return new " << n << "(); }\n"
      << "OSubject* subject_at(OObject& o, int i) { return static_cast<" << n << "&>(o).subject[i]; }\n"
      << "OObserver* observer_at(OObject& o, int i) { return static_cast<" << n << "&>(o).observer[i]; }\n\n";
  write_table(out, n, {"ControlFn", "control", "OControlEvent", "OStatus", true}, c.subjects);
  write_table(out, n, {"ReadyFn", "ready", "OReadyEvent", "void", false}, c.subjects);
  write_table(out, n, {"ConnectFn", "connect", "OConnectEvent", "OStatus", true}, c.observers);
  write_table(out, n, {"NotifyFn", "notify", "ONotifyEvent", "void", false}, c.observers);
  write_extras(out, c);
  out << "}  // namespace\n\n"
      << "const openr_host::ObjectType& " << n << "_object_type() {\n"
      << "  static const openr_host::ObjectType type = {objectName, make, numOfSubject, subjectService, "
         "kReadyFn,\n"
      << "                                             numOfObserver, observerService, kNotifyFn, "
      << c.extras.size() << ", Extra_Entry,\n"
      << "                                             kExtraFn, subject_at, observer_at, kControlFn, "
         "kConnectFn};\n"
      << "  return type;\n}\n\n"
      << "// What the loader looks up in a .bin (weak: a test may link several stubs into one program).\n"
      << "extern \"C\" OPENR_HOST_WEAK const openr_host::ObjectType* "
      << "openr_host_object_type() {\n"
      << "  return &" << n << "_object_type();\n}\n";
  return out.str();
}

bool write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    std::cerr << "stubgen2: cannot write " << path << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: stubgen2 stub.cfg   (writes def.h, entry.h, <ObjectName>Stub.h and "
                 "<ObjectName>Stub.cc here)\n";
    return 2;
  }
  const std::string file = argv[1];
  std::ifstream in(file);
  if (!in) {
    std::cerr << "stubgen2: cannot read " << file << "\n";
    return 1;
  }
  Config config;
  std::string line;
  int number = 0;
  try {
    while (std::getline(in, line)) {
      ++number;
      try {
        parse_line(line, number, config);
      } catch (const Refused& refused) {
        throw Refused{file + ":" + std::to_string(number) + ": " + refused.message};
      }
    }
    check(config, file);
  } catch (const Refused& refused) {
    std::cerr << refused.message << "\n";
    return 1;
  }
  std::cout << "stubgen2: " << config.object << ": " << config.subjects.size() << " subject(s), "
            << config.observers.size() << " observer(s), " << config.extras.size() << " extra entr"
            << (config.extras.size() == 1 ? "y" : "ies") << "\n";
  // The stub's source first and the headers after it, so a Makefile whose headers depend on
  // <Name>Stub.cc (the rule Sony's Makefiles write) sees them up to date on the next run.
  const bool ok = write(config.object + "Stub.cc", stub_cc(config)) &&
                  write(config.object + "Stub.h", stub_h(config)) && write("entry.h", entry_h(config)) &&
                  write("def.h", def_h(config));
  return ok ? 0 : 1;
}
