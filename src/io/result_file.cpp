#include "ascent/io/result_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "ascent/io/input_error.hpp"

namespace ascent::io {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned long> g_counter{0};

// NOTE: appends, not operator+ chains, which trip GCC 12's false -Wrestrict.
[[noreturn]] void cannot_write(const fs::path& file, const std::string& reason) {
  std::string message = "cannot write file: ";
  message += file.string();
  message += " (";
  message += reason;
  message += ')';
  throw InputError(file, 0, 0, message);
}

}  // namespace

ResultFile::ResultFile(const fs::path& file) : file_(file) {
  refuse_link(file);
  // NOTE: a name of this process's own (pid and a counter), so that no other writer shares it;
  // O_EXCL | O_NOFOLLOW refuse whatever is already there, a link above all.
  for (int attempt = 0;; ++attempt) {
    std::string name = ".";
    name += file.filename().string();
    name += '.';
    name += std::to_string(::getpid());
    name += '.';
    name += std::to_string(g_counter.fetch_add(1));
    name += ".part";
    temporary_ = file.parent_path() / name;
    const int fd =
        ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      stream_ = ::fdopen(fd, "wb");
      if (stream_ == nullptr) {
        const int error = errno;
        ::close(fd);
        ::unlink(temporary_.c_str());
        cannot_write(file_, std::strerror(error));
      }
      return;
    }
    if (errno != EEXIST || attempt >= 100) cannot_write(file_, std::strerror(errno));
  }
}

ResultFile::~ResultFile() {
  if (stream_ != nullptr) std::fclose(stream_);
  if (!committed_) ::unlink(temporary_.c_str());
}

void ResultFile::fail(const std::string& reason) const { cannot_write(file_, reason); }

void ResultFile::write(const char* data, std::size_t n) {
  if (n > 0 && std::fwrite(data, 1, n, stream_) != n) fail(std::strerror(errno));
}

void ResultFile::commit() {
  std::FILE* f = stream_;
  stream_ = nullptr;
  const bool ok = std::fflush(f) == 0 && std::ferror(f) == 0;
  const int error = errno;
  if (std::fclose(f) != 0 || !ok) fail(std::strerror(ok ? errno : error));
  // NOTE: rename(2) replaces a link at the name itself, never its target.
  if (std::rename(temporary_.c_str(), file_.c_str()) != 0) fail(std::strerror(errno));
  committed_ = true;
}

void write_result_file(const fs::path& file, const std::string& text) {
  ResultFile out(file);
  out.write(text.data(), text.size());
  out.commit();
}

void refuse_link(const fs::path& file) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(file, ec)))
    throw InputError(file, 0, 0,
                     "is a symbolic link: ascent never writes through one (remove it, or choose "
                     "another output folder)");
}

void create_output_folder(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(folder, 0, 0, "cannot create the output folder: " + ec.message());
  if (!fs::is_directory(folder, ec))
    throw InputError(folder, 0, 0, "the output folder exists and is not a folder");
}

FolderLock::FolderLock(const fs::path& folder) {
  const fs::path file = folder / kFileName;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0)
    throw InputError(
        file, 0, 0,
        std::string("cannot create the output folder's lock file: ") + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      std::string message = "the output folder is in use by another ascent run (it holds the lock ";
      message += file.string();
      message += "): wait for that run to end, or choose another output folder";
      throw InputError(folder, 0, 0, message);
    }
    throw InputError(file, 0, 0,
                     std::string("cannot lock the output folder: ") + std::strerror(error));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace ascent::io
