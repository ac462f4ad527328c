// The memory-stick loader: a stick of two objects (fake_object.cc, built as .bin files
// are) loads, one of them gzipped, with the FAT stick's case-insensitive paths; the two
// talk over CONNECT.CFG; a file an object opens under /MS/ is the stick's. Every kind of
// bad stick is refused before anything runs, naming the file and the line.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "openr_host/memory_stick.hpp"
#include "openr_host/runtime.hpp"
#include "openr_host/virtual_robot_comm.hpp"

namespace {

namespace fs = std::filesystem;

// A robot that does nothing: these objects talk only to each other.
class StillRobot final : public openr_host::OVirtualRobotComm {
 public:
  void play_frame(const openr_host::EffectorFrame&, const openr_host::PowerState&, OSensorFrameVectorData&,
                  int) override {}
  void write_sample(OSensorFrameVectorData&, int) const override {}
  bool capture(OFbkImageVectorData&, std::uint16_t) override { return false; }
};

std::vector<unsigned char> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& path, const std::vector<unsigned char>& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::vector<unsigned char> gzip(const std::vector<unsigned char>& bytes) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::vector<unsigned char> out(deflateBound(&z, bytes.size()) + 64);
  z.next_in = const_cast<unsigned char*>(bytes.data());
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

const char* const kConnect = "FakeSubject.Text.char.S FakeObserver.Text.char.O\n";

// A stick in a fresh directory: the directories in lower case, as a PC may have copied
// them; OBJECT.CFG names them in upper case, as Sony's sticks do. The subject gzipped.
struct Stick {
  explicit Stick(const std::string& name) : dir(fs::temp_directory_path() / ("klopfdog-stick-" + name)) {
    fs::remove_all(dir);
    write_file(dir / "open-r/mw/objs/sbj.bin", gzip(read_file(FAKE_SUBJECT_BIN)));
    write_file(dir / "open-r/mw/objs/obs.bin", read_file(FAKE_OBSERVER_BIN));
    objects("/MS/OPEN-R/MW/OBJS/SBJ.BIN\n/MS/OPEN-R/MW/OBJS/OBS.BIN\n");
    connect(kConnect);
  }
  ~Stick() { fs::remove_all(dir); }
  void objects(const std::string& text) const { write_text(dir / "open-r/mw/conf/object.cfg", text); }
  void connect(const std::string& text) const { write_text(dir / "open-r/mw/conf/connect.cfg", text); }
  // The loader's complaint, or "" if it loads.
  std::string refusal() const {
    try {
      openr_host::MemoryStick stick(dir.string());
    } catch (const openr_host::StickError& error) {
      return error.what();
    }
    return "";
  }
  fs::path dir;
};

TEST(MemoryStick, LoadsGzippedAndPlainObjectsThatTalkToEachOtherAndOpenTheSticksFiles) {
  Stick s("good");
  openr_host::MemoryStick stick(s.dir.string());
  ASSERT_EQ(stick.types().size(), 2u);
  EXPECT_STREQ(stick.types()[0]->name, "FakeSubject");
  EXPECT_STREQ(stick.types()[1]->name, "FakeObserver");
  StillRobot robot;
  openr_host::RuntimeConfig config;
  config.connect_cfg = stick.connect_cfg();
  config.print_log = false;
  {
    openr_host::Runtime runtime(config, robot);
    for (const auto* type : stick.types()) runtime.add_object(*type);
    runtime.boot();
    for (int i = 0; i < 10; ++i) runtime.cycle();
    runtime.shutdown();
  }
  std::ifstream received(s.dir / "RECEIVED.TXT");
  const std::string text((std::istreambuf_iterator<char>(received)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "hello 1\nhello 2\nhello 3\n") << "each AssertReady brings one line, written under /MS/";
}

TEST(MemoryStick, PathsUnderMsResolveIgnoringCase) {
  Stick s("paths");
  EXPECT_EQ(openr_host::resolve_ms_path(s.dir.string(), "/MS/OPEN-R/MW/CONF/OBJECT.CFG"),
            (s.dir / "open-r/mw/conf/object.cfg").string());
  EXPECT_EQ(openr_host::resolve_ms_path(s.dir.string(), "/MS/OPEN-R/MW/NEW/FILE.TXT"),
            (s.dir / "open-r/mw/NEW/FILE.TXT").string())
      << "what does not exist yet keeps its name";
  EXPECT_EQ(openr_host::resolve_ms_path(s.dir.string(), "/tmp/x"), "/tmp/x");
}

// The complaint names the file and line and says what is wrong.
void expect_refused(const std::string& refusal, const std::string& where, const std::string& what) {
  EXPECT_NE(refusal.find(where), std::string::npos) << refusal;
  EXPECT_NE(refusal.find(what), std::string::npos) << refusal;
}

TEST(MemoryStick, RefusesAMissingCorruptOrForeignObject) {
  Stick s("bad-objects");
  s.objects("/MS/OPEN-R/MW/OBJS/SBJ.BIN\n\n/MS/OPEN-R/MW/OBJS/NONE.BIN\n");
  expect_refused(s.refusal(), "object.cfg:3: ", "no such object");

  auto plain = read_file(FAKE_SUBJECT_BIN);
  auto gz = gzip(plain);
  gz.resize(gz.size() / 2);
  write_file(s.dir / "open-r/mw/objs/cut.bin", gz);
  s.objects("/MS/OPEN-R/MW/OBJS/CUT.BIN\n");
  expect_refused(s.refusal(), "object.cfg:1: ", "corrupt or cut short");

  write_text(s.dir / "open-r/mw/objs/text.bin", "not an object at all\n");
  s.objects("# a comment\n/MS/OPEN-R/MW/OBJS/TEXT.BIN\n");
  expect_refused(s.refusal(), "object.cfg:2: ", "no ELF header");

  auto elf32 = plain;
  elf32[4] = 1;  // EI_CLASS: ELFCLASS32
  write_file(s.dir / "open-r/mw/objs/elf32.bin", elf32);
  s.objects("/MS/OPEN-R/MW/OBJS/ELF32.BIN\n");
  expect_refused(s.refusal(), "object.cfg:1: ", "another ABI: a 32-bit ELF");

  auto mips = plain;
  mips[18] = 8;  // e_machine: EM_MIPS, the ERS-7's own (Sony's mkbin)
  mips[19] = 0;
  write_file(s.dir / "open-r/mw/objs/mips.bin", mips);
  s.objects("/MS/OPEN-R/MW/OBJS/MIPS.BIN\n");
  expect_refused(s.refusal(), "object.cfg:1: ", "another ABI: a 64-bit ELF for MIPS");

  auto tag = plain;  // the ABI tag's text changed: "klopfdog-openr-host-1" -> "...-9"
  const std::string abi = OPENR_HOST_ABI;
  auto at = std::search(tag.begin(), tag.end(), abi.begin(), abi.end());
  ASSERT_NE(at, tag.end());
  at[static_cast<long>(abi.size()) - 1] = '9';
  write_file(s.dir / "open-r/mw/objs/tag.bin", tag);
  s.objects("/MS/OPEN-R/MW/OBJS/TAG.BIN\n");
  expect_refused(s.refusal(), "object.cfg:1: ", "built for another ABI: 'klopfdog-openr-host-9'");

  s.objects("/MS/OPEN-R/MW/OBJS/SBJ.BIN extra\n");
  expect_refused(s.refusal(), "object.cfg:1: ", "one object path under /MS/ a line");
  s.objects("OPEN-R/MW/OBJS/SBJ.BIN\n");
  expect_refused(s.refusal(), "object.cfg:1: ", "one object path under /MS/ a line");
  s.objects("/MS/OPEN-R/MW/OBJS/SBJ.BIN\n/MS/OPEN-R/MW/OBJS/SBJ.BIN\n");
  expect_refused(s.refusal(), "object.cfg:2: ", "declares service FakeSubject.Text.char.S");
}

TEST(MemoryStick, RefusesABadConnectCfg) {
  Stick s("bad-connect");
  EXPECT_EQ(s.refusal(), "");
  s.connect(std::string(kConnect) + "FakeSubject.Text.char.S\n");
  expect_refused(s.refusal(), "connect.cfg:2: ", "expected two services");
  s.connect("# wiring\nFakeSubject.Nothing.char.S FakeObserver.Text.char.O\n");
  expect_refused(s.refusal(), "connect.cfg:2: ", "unknown service FakeSubject.Nothing.char.S");
  s.connect("Stranger.Text.char.S FakeObserver.Text.char.O\n");
  expect_refused(s.refusal(), "connect.cfg:1: ", "unknown object Stranger");
  s.connect("FakeSubject.Text.char.S OVirtualRobotComm.Speaker.char.O\n");
  expect_refused(s.refusal(), "connect.cfg:1: ", "OVirtualRobotComm has no service");
  s.connect("FakeSubject.Text.char.S FakeObserver.Text.OCommandVectorData.O\n");
  expect_refused(s.refusal(), "connect.cfg:1: ", "data types differ");
  s.connect("FakeObserver.Text.char.O FakeSubject.Text.char.S\n");
  expect_refused(s.refusal(), "connect.cfg:1: ", "must be a subject (.S)");
  s.connect("FakeSubject.Text.S FakeObserver.Text.char.O\n");
  expect_refused(s.refusal(), "connect.cfg:1: ", "is not a service");
  fs::remove(s.dir / "open-r/mw/conf/connect.cfg");
  expect_refused(s.refusal(), "CONNECT.CFG", "cannot read");
}

}  // namespace
