// Opening and reading the files a user names (mission files, thrust curves, data tables, a
// study's own files), with the one set of messages for a file that cannot be read.
//
// Only regular files are read (a symbolic link is followed to one): a device such as /dev/zero
// would never end and a FIFO would block, so both are refused before anything is read, as is a
// file larger than the limit of its kind (kMaxInputBytes for what a user writes by hand or
// tabulates: mission files and their data files).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ascent::io {

/// The largest mission file or data file read: 64 MiB (docs/mission-file.md, "Data files").
inline constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t{64} << 20;
/// No limit (a study's own samples.csv, which grows with the number of samples).
inline constexpr std::uintmax_t kNoSizeLimit = UINTMAX_MAX;

/// Why a file cannot be read, if it cannot.
enum class Unreadable { no, missing, directory, denied, link_loop, not_regular, too_large };
/// Checks that `file` exists, is a regular file (a link followed) of at most `max_bytes` and
/// opens for reading (it is opened and closed; a FIFO is never waited on).
Unreadable why_unreadable(const std::filesystem::path& file,
                          std::uintmax_t max_bytes = kMaxInputBytes);
/// Why `file` cannot be read, in words after "cannot open ...: " (e.g. "no such file", "not a
/// regular file but a FIFO", "larger than the 64 MiB limit (67108865 bytes)").
std::string unreadable_text(const std::filesystem::path& file, Unreadable why,
                            std::uintmax_t max_bytes = kMaxInputBytes);

/// `file`, opened for reading (binary). Throws InputError naming the file, with `what` naming its
/// kind ("file", "mission file"): "cannot open WHAT: " and unreadable_text().
std::ifstream open_input(const std::filesystem::path& file, std::string_view what = "file",
                         std::uintmax_t max_bytes = kMaxInputBytes);

/// The whole of `file`, as open_input opens it; "read error" when reading fails part-way.
std::string read_text_file(const std::filesystem::path& file, std::string_view what = "file",
                           std::uintmax_t max_bytes = kMaxInputBytes);

}  // namespace ascent::io
