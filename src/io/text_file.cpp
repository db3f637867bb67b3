#include "ascent/io/text_file.hpp"

#include <iterator>
#include <system_error>

#include "ascent/io/input_error.hpp"

namespace ascent::io {

namespace {

Unreadable status_of(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) return Unreadable::missing;
  if (std::filesystem::is_directory(status)) return Unreadable::directory;
  return Unreadable::no;
}

}  // namespace

Unreadable why_unreadable(const std::filesystem::path& file) {
  const Unreadable status = status_of(file);
  if (status != Unreadable::no) return status;
  return std::ifstream(file, std::ios::binary) ? Unreadable::no : Unreadable::denied;
}

std::ifstream open_input(const std::filesystem::path& file, std::string_view what) {
  const std::string kind(what);
  switch (status_of(file)) {
    case Unreadable::missing:
      throw InputError(file, 0, 0, "cannot open " + kind + ": no such file");
    case Unreadable::directory:
      throw InputError(file, 0, 0, "cannot open " + kind + ": it is a directory");
    default:
      break;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, 0, "cannot open " + kind + " for reading");
  return in;
}

std::string read_text_file(const std::filesystem::path& file, std::string_view what) {
  std::ifstream in = open_input(file, what);
  // NOTE: read at once into a string of the file's size (a 50 MB samples.csv through a
  // stringstream was copied twice more); to the end where the file has no size.
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) {
    in.clear();
    in.seekg(0);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(file, 0, 0, "read error");
    return text;
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (size > 0 && !in.read(text.data(), size)) throw InputError(file, 0, 0, "read error");
  return text;
}

}  // namespace ascent::io
