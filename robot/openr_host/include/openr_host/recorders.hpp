// Host only: what the emulator records of a run, written atomically (a temporary file
// beside the target, synced and renamed over it by close()), so a reader never sees a
// half-written log. Both open their file and buffer up front; a frame allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace openr_host {

// An output file that appears at `path` only once it is complete.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws std::runtime_error when it cannot be created
  ~AtomicFile();                          // without close(): the temporary file is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t bytes);
  void write_at(long offset, const void* data, std::size_t bytes);  // rewrites bytes already written
  void close();  // flush, fsync, rename over `path`; throws on failure
  const std::string& path() const { return path_; }

 private:
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
  std::unique_ptr<char[]> buffer_;
  bool failed_ = false;
};

// --joint-log: a CSV of the simulated dog's joints, one row per 8 ms frame. The header
// is `time_s` and then each joint's OPEN-R locator (Model Information for ERS-7, A.1):
// the 18 servo joints in klopfdog's joint order, then the left and right ear; angles in
// radians (an ear: 0 down, kEarUpRad up, its kinematic angle in the view).
class JointLog {
 public:
  explicit JointLog(const std::string& path);
  void write_frame(double time_s, const double* radians, std::size_t count);
  void close() { file_.close(); }
  static constexpr std::size_t kColumns = 20;

 private:
  AtomicFile file_;
};

// --speaker-wav: what the objects play on the speaker, mixed, as a 16 kHz 16-bit mono
// WAV, from the first sound on (silence where nothing plays).
class SpeakerWav {
 public:
  explicit SpeakerWav(const std::string& path);
  bool started() const { return samples_ > 0; }
  void write_frame(const int* samples, std::size_t count);  // 16 kHz samples, clamped to 16 bits
  void close();                                             // completes the header's sizes
  static constexpr int kRate = 16000;

 private:
  AtomicFile file_;
  std::size_t samples_ = 0;
};

}  // namespace openr_host
