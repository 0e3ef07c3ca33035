// AtomicFile: an output file that appears complete or not at all. Every writer of the harness goes
// through it (CSV, parameter JSON, images, OBJ sequences, bakes, renders, screenshots).
//
// use:  AtomicFile file(path);         // the temporary is made now: a bad path fails before any work
//       file.stream() << ...;          // or a library writes file.temp_path() itself (OpenImageIO)
//       file.commit();                 // the target appears, whole
//
// The bytes go to a temporary in the target's directory, ".<stem>.tmp-<random><extension>": the
// same file system, so the rename is atomic, and the target's extension, because some writers pick
// the format by it. commit() closes the stream, fsyncs the temporary (so that a crash after the
// rename cannot leave an empty or partial target) and renames it over the target. Destruction
// without a commit, or a commit that fails, removes the temporary and leaves the target as it was.
// Files that must appear together (an OBJ sequence, a bake, a turntable, the IBL maps) go in an
// AtomicFileSet: its commit() first finishes every file (close, fsync: where writes fail), then
// renames them all. "-" is standard output, written directly (a pipe cannot be taken back). Errors
// throw std::runtime_error, "cannot write <path>: <why>". In a program that installed the interrupt
// cleanup (harness/io/interrupt_cleanup.hpp), SIGINT and SIGTERM remove the temporaries too.
#pragma once

#include <deque>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

namespace criminowl::harness {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  // The temporary, for writers that open a file by name; empty for "-" and once committed.
  const std::string& temp_path() const { return temp_path_; }
  // The temporary as a binary stream (opened on first use), or standard output for "-".
  std::ostream& stream();
  // The bytes are all written: closes and fsyncs the temporary now (commit() does it otherwise). A
  // set of many files finishes each as it is done, so that few stay open.
  void finish();
  void commit();

 private:
  friend class AtomicFileSet;
  void publish();  // renames the finished temporary over the target
  void discard() noexcept;

  std::string path_;
  std::string temp_path_;
  std::unique_ptr<std::ofstream> file_;
  bool finished_ = false;
};

// Several AtomicFiles that appear together or not at all (a rename within one directory does not
// fail once the temporaries are finished, short of the directory going away).
class AtomicFileSet {
 public:
  // A new file of the set; the reference stays valid as the set grows.
  AtomicFile& add(std::string path);
  // Finishes every file, then renames them all; returns their paths in the order added. On an
  // error no file of the set appears.
  std::vector<std::string> commit();
  size_t size() const { return files_.size(); }

 private:
  std::deque<AtomicFile> files_;
};

}  // namespace criminowl::harness
