// Writing result files safely in an output folder that others can write into too:
//  - each file is written under a temporary name of its own, created new (O_CREAT | O_EXCL |
//    O_NOFOLLOW: never through a symbolic link planted in the folder, never into an existing
//    file), and renamed to its name only once written whole: a full disk or a failure leaves the
//    earlier file or none, never a half-written one, and the temporary is removed;
//  - an entry of the output folder that is a symbolic link is refused, not followed;
//  - FolderLock: an exclusive flock(2) on OUT/.ascent.lock for the whole of a run, so that two runs
//    into one folder cannot mix their results (the second is refused).
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

namespace ascent::io {

/// A file being written: created under a temporary name beside `file`, renamed to `file` by
/// commit(), removed by the destructor when not committed. Throws InputError (file, 0, 0,
/// "cannot write ...") on any failure.
class ResultFile {
 public:
  explicit ResultFile(const std::filesystem::path& file);
  ~ResultFile();
  ResultFile(const ResultFile&) = delete;
  ResultFile& operator=(const ResultFile&) = delete;

  /// The stream to write to (fully buffered by stdio; the caller may setvbuf before writing).
  std::FILE* stream() const { return stream_; }
  const std::filesystem::path& file() const { return file_; }
  /// The temporary name the bytes go to until commit().
  const std::filesystem::path& temporary() const { return temporary_; }
  /// Writes `n` bytes; throws on failure.
  void write(const char* data, std::size_t n);
  /// Closes the temporary file, checking that every byte was written, and renames it to file().
  void commit();
  /// Throws InputError naming file(): "cannot write file: FILE (REASON)".
  [[noreturn]] void fail(const std::string& reason) const;

 private:
  std::filesystem::path file_;
  std::filesystem::path temporary_;
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
};

/// Writes `text` to `file` through a ResultFile.
void write_result_file(const std::filesystem::path& file, const std::string& text);

/// Throws InputError when `file` is a symbolic link: "FILE: error: is a symbolic link: ascent
/// never writes through one (remove it, or choose another output folder)".
void refuse_link(const std::filesystem::path& file);

/// Creates `folder` (and its parents) if need be; throws InputError when it cannot, or when it
/// exists as something else than a folder.
void create_output_folder(const std::filesystem::path& folder);

/// An exclusive lock on an output folder, held from construction to destruction.
class FolderLock {
 public:
  static constexpr const char* kFileName = ".ascent.lock";
  /// Locks `folder` (which must exist) without waiting: throws InputError when another run holds
  /// it ("the output folder is in use by another ascent run ..."), or when the lock
  /// file cannot be created.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace ascent::io
