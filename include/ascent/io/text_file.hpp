// Opening and reading the files a user names (mission files, thrust curves, data tables, a
// study's own files), with the one set of messages for a file that cannot be read.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ascent::io {

/// Why a file cannot be read, if it cannot.
enum class Unreadable { no, missing, directory, denied };
/// Checks that `file` exists, is not a directory and opens for reading (it is opened and closed).
Unreadable why_unreadable(const std::filesystem::path& file);

/// `file`, opened for reading (binary). Throws InputError naming the file, with `what` naming its
/// kind ("file", "mission file"): "cannot open WHAT: no such file", "cannot open WHAT: it is a
/// directory" or "cannot open WHAT for reading".
std::ifstream open_input(const std::filesystem::path& file, std::string_view what = "file");

/// The whole of `file`, as open_input opens it; "read error" when reading fails part-way.
std::string read_text_file(const std::filesystem::path& file, std::string_view what = "file");

}  // namespace ascent::io
