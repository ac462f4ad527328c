#include "openr_host/recorders.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "openr_host/virtual_robot_comm.hpp"

namespace openr_host {

namespace {
constexpr std::size_t kBufferBytes = 1 << 16;
}

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".tmp." + std::to_string(::getpid())) {
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(temporary_ + ": cannot create: " + std::strerror(errno));
  buffer_ = std::make_unique<char[]>(kBufferBytes);
  std::setvbuf(file_, buffer_.get(), _IOFBF, kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(temporary_.c_str());
  }
}

void AtomicFile::write(const void* data, std::size_t bytes) {
  if (file_ != nullptr && std::fwrite(data, 1, bytes, file_) != bytes) failed_ = true;
}

void AtomicFile::write_at(long offset, const void* data, std::size_t bytes) {
  if (file_ == nullptr) return;
  const long end = std::ftell(file_);
  if (std::fseek(file_, offset, SEEK_SET) != 0) failed_ = true;
  write(data, bytes);
  if (std::fseek(file_, end, SEEK_SET) != 0) failed_ = true;
}

void AtomicFile::close() {
  if (file_ == nullptr) return;
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) failed_ = true;
  std::fclose(file_);
  file_ = nullptr;
  if (failed_) {
    std::remove(temporary_.c_str());
    throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary_.c_str());
    throw std::runtime_error(path_ + ": cannot replace: " + reason);
  }
  auto directory = std::filesystem::path(path_).parent_path();
  if (directory.empty()) directory = ".";
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

JointLog::JointLog(const std::string& path) : file_(path) {
  std::string header = "time_s";
  for (int j = 0; j < klopfdog::ers7::kJointCount; ++j) header += std::string(",") + joint_locator(j);
  for (int e = 0; e < kEarCount; ++e) header += std::string(",") + ear_locator(e);
  header += '\n';
  file_.write(header.data(), header.size());
}

void JointLog::write_frame(double time_s, const double* radians, std::size_t count) {
  char line[kColumns * 24 + 32];
  int n = std::snprintf(line, sizeof line, "%.3f", time_s);
  for (std::size_t i = 0; i < count && i < kColumns; ++i)
    n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), ",%.6f", radians[i]);
  line[n++] = '\n';
  file_.write(line, static_cast<std::size_t>(n));
}

namespace {
void put32(unsigned char* at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) at[i] = static_cast<unsigned char>(v >> (8 * i));
}
void put16(unsigned char* at, std::uint16_t v) {
  at[0] = static_cast<unsigned char>(v);
  at[1] = static_cast<unsigned char>(v >> 8);
}
// The 44-byte RIFF header of 16-bit mono PCM at kRate with `data_bytes` of samples.
void wav_header(unsigned char* h, std::uint32_t data_bytes) {
  std::memcpy(h, "RIFF", 4);
  put32(h + 4, 36 + data_bytes);
  std::memcpy(h + 8, "WAVEfmt ", 8);
  put32(h + 16, 16);
  put16(h + 20, 1);  // PCM
  put16(h + 22, 1);  // mono
  put32(h + 24, SpeakerWav::kRate);
  put32(h + 28, SpeakerWav::kRate * 2);
  put16(h + 32, 2);
  put16(h + 34, 16);
  std::memcpy(h + 36, "data", 4);
  put32(h + 40, data_bytes);
}
}  // namespace

SpeakerWav::SpeakerWav(const std::string& path) : file_(path) {
  unsigned char header[44];
  wav_header(header, 0);
  file_.write(header, sizeof header);
}

void SpeakerWav::write_frame(const int* samples, std::size_t count) {
  unsigned char bytes[512];
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const int v = samples[i] < -32768 ? -32768 : (samples[i] > 32767 ? 32767 : samples[i]);
    put16(bytes + n, static_cast<std::uint16_t>(static_cast<std::int16_t>(v)));
    n += 2;
    if (n == sizeof bytes) {
      file_.write(bytes, n);
      n = 0;
    }
  }
  file_.write(bytes, n);
  samples_ += count;
}

void SpeakerWav::close() {
  unsigned char header[44];
  wav_header(header, static_cast<std::uint32_t>(samples_ * 2));
  file_.write_at(0, header, sizeof header);
  file_.close();
}

}  // namespace openr_host
