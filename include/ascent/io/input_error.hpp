// The one error type for bad user input read from a file: it names the file, line and column.
#pragma once

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ascent::io {

/// An error in a user's input file. line and column are 1-based; 0 means "not applicable".
/// what() gives the single message the command line prints: "FILE:LINE:COLUMN: error: MESSAGE".
class InputError : public std::runtime_error {
 public:
  InputError(std::filesystem::path file, int line, int column, const std::string& message)
      : std::runtime_error(format(file, line, column, message)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        message_(message) {}

  const std::filesystem::path& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }
  /// The message without the location prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  static std::string format(const std::filesystem::path& file, int line, int column,
                            const std::string& message) {
    // NOTE: an ostringstream, not operator+ chains, which trip GCC 12's false -Wrestrict.
    std::ostringstream s;
    s << file.string();
    if (line > 0) {
      s << ':' << line;
      if (column > 0) s << ':' << column;
    }
    s << ": error: " << message;
    return s.str();
  }

  std::filesystem::path file_;
  int line_;
  int column_;
  std::string message_;
};

/// The most characters of a user's input a message quotes (quoted_input).
inline constexpr std::size_t kQuotedInputLength = 48;

/// `text` between `quote` characters for a message, cut to kQuotedInputLength bytes (never inside
/// a UTF-8 character) with "..." and the full length after it when longer: a 10 MB number in a
/// file is quoted as its first characters, not whole.
inline std::string quoted_input(std::string_view text, char quote = '\'') {
  if (text.size() <= kQuotedInputLength) return quote + std::string(text) + quote;
  std::size_t n = kQuotedInputLength;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  std::size_t characters = 0;  // UTF-8 characters: the bytes that do not continue one
  for (const char c : text) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return quote + std::string(text.substr(0, n)) + "..." + quote + " (" +
         std::to_string(characters) + " characters)";
}

}  // namespace ascent::io
