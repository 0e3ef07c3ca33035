// AtomicFile (see atomic_file.hpp).
#include "harness/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "harness/io/interrupt_cleanup.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#define CRIMINOWL_HAS_FSYNC 1
#endif

namespace criminowl::harness {

namespace fs = std::filesystem;

namespace {

constexpr int kNameAttempts = 8;

[[noreturn]] void cannot_write(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write " + path + ": " + why);
}

// Creates ".<stem>.tmp-<random><extension>" beside the target, exclusively ("wx"): two runs never
// share one.
std::string create_temporary(const std::string& path) {
  const fs::path target(path);
  std::random_device random;
  for (int attempt = 0; attempt < kNameAttempts; ++attempt) {
    char tag[16];
    std::snprintf(tag, sizeof tag, "%08x", unsigned(random()));
    const fs::path candidate =
        target.parent_path() / ("." + target.stem().string() + ".tmp-" + tag + target.extension().string());
    const interrupt::InterruptDeferral defer;  // the file and its record appear together
    if (std::FILE* file = std::fopen(candidate.string().c_str(), "wx")) {
      std::fclose(file);
      interrupt::track(candidate.string());
      return candidate.string();
    }
    if (errno != EEXIST) cannot_write(path, std::strerror(errno));
  }
  cannot_write(path, "no free temporary name");
}

// The file's bytes on the disk before it is renamed: without this a crash soon after the rename can
// leave the target empty on file systems that delay the data (ext4's delayed allocation).
void sync_file(const std::string& temp, const std::string& path) {
#ifdef CRIMINOWL_HAS_FSYNC
  const int fd = ::open(temp.c_str(), O_WRONLY);
  if (fd < 0) cannot_write(path, std::strerror(errno));
  const bool synced = ::fsync(fd) == 0;
  const int sync_errno = errno;
  ::close(fd);
  if (!synced) cannot_write(path, std::string("fsync: ") + std::strerror(sync_errno) + " (disk full?)");
#else
  (void)temp, (void)path;
#endif
}

// The rename itself on the disk. Best effort: the file is complete whether or not this succeeds.
void sync_directory(const fs::path& dir) {
#ifdef CRIMINOWL_HAS_FSYNC
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
#else
  (void)dir;
#endif
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") return;
  std::error_code ec;
  if (fs::is_directory(path_, ec)) cannot_write(path_, "is a directory");
  const fs::path parent = fs::path(path_).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) cannot_write(path_, parent.string() + " is not a directory");
  temp_path_ = create_temporary(path_);
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : path_(std::move(other.path_)),
      temp_path_(std::move(other.temp_path_)),
      file_(std::move(other.file_)),
      finished_(other.finished_) {
  other.temp_path_.clear();
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
  file_.reset();
  if (temp_path_.empty()) return;
  const interrupt::InterruptDeferral defer;
  std::error_code ec;
  fs::remove(temp_path_, ec);
  interrupt::untrack(temp_path_);
  temp_path_.clear();
}

std::ostream& AtomicFile::stream() {
  if (path_ == "-") return std::cout;
  if (temp_path_.empty() || finished_) throw std::logic_error("AtomicFile::stream: " + path_ + " is already committed");
  if (!file_) {
    file_ = std::make_unique<std::ofstream>(temp_path_, std::ios::binary | std::ios::trunc);
    if (!*file_) cannot_write(path_, "cannot open the temporary " + temp_path_);
  }
  return *file_;
}

void AtomicFile::commit() {
  if (path_ == "-") {
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("cannot write <stdout>");
    return;
  }
  finish();
  publish();
}

void AtomicFile::finish() {
  if (path_ == "-") return;
  if (temp_path_.empty()) throw std::logic_error("AtomicFile: " + path_ + " is already committed");
  if (finished_) return;
  try {
    if (file_) {
      file_->close();
      if (file_->fail()) cannot_write(path_, "write failed (disk full?)");
      file_.reset();
    }
    sync_file(temp_path_, path_);
  } catch (...) {
    discard();
    throw;
  }
  finished_ = true;
}

void AtomicFile::publish() {
  if (path_ == "-") return;
  const interrupt::InterruptDeferral defer;  // renamed and forgotten together
  std::error_code ec;
  fs::rename(temp_path_, path_, ec);
  if (ec) {
    discard();
    cannot_write(path_, ec.message());
  }
  interrupt::untrack(temp_path_);
  temp_path_.clear();
  sync_directory(fs::path(path_).parent_path());
}

AtomicFile& AtomicFileSet::add(std::string path) { return files_.emplace_back(std::move(path)); }

std::vector<std::string> AtomicFileSet::commit() {
  for (auto& file : files_) file.finish();
  std::vector<std::string> paths;
  const interrupt::InterruptDeferral defer;  // a signal waits until every file is renamed
  for (auto& file : files_) {
    file.publish();
    paths.push_back(file.path());
  }
  files_.clear();
  return paths;
}

}  // namespace criminowl::harness
