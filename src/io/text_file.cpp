#include "ascent/io/text_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>

#include "ascent/io/input_error.hpp"

namespace ascent::io {

namespace {

/// A file descriptor, closed when it goes.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

/// Opens `file` for reading and checks what it is; `fd` receives the open descriptor when it can
/// be read. NOTE: O_NONBLOCK, so that opening a FIFO does not wait for a writer; the kind is
/// then checked on the open file (fstat), not on the name, which another process could change.
Unreadable probe(const std::filesystem::path& file, std::uintmax_t max_bytes, int& fd,
                 std::uintmax_t& size) {
  fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    switch (errno) {
      case ENOENT:
      case ENOTDIR:
        return Unreadable::missing;
      case ELOOP:
        return Unreadable::link_loop;
      case EISDIR:
        return Unreadable::directory;
      case ENXIO:  // a socket, or a FIFO opened without a writer on some systems
        return Unreadable::not_regular;
      default:
        return Unreadable::denied;
    }
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) return Unreadable::denied;
  size = static_cast<std::uintmax_t>(st.st_size);
  if (S_ISDIR(st.st_mode)) return Unreadable::directory;
  if (!S_ISREG(st.st_mode)) return Unreadable::not_regular;
  if (size > max_bytes) return Unreadable::too_large;
  return Unreadable::no;
}

std::string kind_of(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return "a special file";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "a special file";
}

std::string mebibytes(std::uintmax_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                 : std::to_string(bytes) + " bytes";
}

[[noreturn]] void fail(const std::filesystem::path& file, std::string_view what, Unreadable why,
                       std::uintmax_t max_bytes) {
  const std::string kind(what);
  if (why == Unreadable::denied)
    throw InputError(file, 0, 0, "cannot open " + kind + " for reading");
  throw InputError(file, 0, 0,
                   "cannot open " + kind + ": " + unreadable_text(file, why, max_bytes));
}

}  // namespace

Unreadable why_unreadable(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  int fd = -1;
  std::uintmax_t size = 0;
  const Unreadable why = probe(file, max_bytes, fd, size);
  const Descriptor closer(fd);
  return why;
}

std::string unreadable_text(const std::filesystem::path& file, Unreadable why,
                            std::uintmax_t max_bytes) {
  switch (why) {
    case Unreadable::no:
      return "";
    case Unreadable::missing:
      return "no such file";
    case Unreadable::directory:
      return "it is a directory";
    case Unreadable::denied:
      return "not readable";
    case Unreadable::link_loop:
      return "a loop of symbolic links";
    case Unreadable::not_regular:
      return "not a regular file but " + kind_of(file);
    case Unreadable::too_large: {
      std::error_code ec;
      const std::uintmax_t size = std::filesystem::file_size(file, ec);
      return "larger than the " + mebibytes(max_bytes) + " limit for input files" +
             (ec ? std::string() : " (" + std::to_string(size) + " bytes)");
    }
  }
  return "";
}

std::ifstream open_input(const std::filesystem::path& file, std::string_view what,
                         std::uintmax_t max_bytes) {
  const Unreadable why = why_unreadable(file, max_bytes);
  if (why != Unreadable::no) fail(file, what, why, max_bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, what, Unreadable::denied, max_bytes);
  return in;
}

std::string read_text_file(const std::filesystem::path& file, std::string_view what,
                           std::uintmax_t max_bytes) {
  int fd = -1;
  std::uintmax_t size = 0;
  const Unreadable why = probe(file, max_bytes, fd, size);
  const Descriptor closer(fd);
  if (why != Unreadable::no) fail(file, what, why, max_bytes);
  // NOTE: read at once into a string of the file's size (a 50 MB samples.csv through a
  // stringstream was copied twice more); a file that grows meanwhile is read to the limit.
  std::string text(static_cast<std::size_t>(size), '\0');
  std::size_t done = 0;
  for (;;) {
    if (done == text.size()) {
      if (text.size() >= max_bytes) break;
      text.resize(text.size() + std::max<std::size_t>(4096, text.size() / 2));
    }
    const ::ssize_t n = ::read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(file, 0, 0, "read error");
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  text.resize(done);
  if (done > max_bytes) fail(file, what, Unreadable::too_large, max_bytes);
  return text;
}

}  // namespace ascent::io
