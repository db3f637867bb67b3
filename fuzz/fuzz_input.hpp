// Shared by the libFuzzer harnesses: each input is written to a regular file in a private
// temporary folder (the readers take files, as the command does) and handed to one reader. A
// reader may refuse an input only with ascent::io::InputError; anything else (another exception,
// a sanitizer report, an assertion) is a finding and stops the run.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace ascent::fuzz {

/// The private folder, made on first use; `examples/data` is copied into it as `data/`, so that
/// a mission's data files (`thrust_file = "data/Cesaroni_M1670.eng"`) resolve as in examples/.
inline const std::filesystem::path& work_folder() {
  static const std::filesystem::path folder = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "ascent-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    const std::filesystem::path f(pattern);
    std::filesystem::copy(std::filesystem::path(ASCENT_SOURCE_DIR) / "examples" / "data",
                          f / "data", std::filesystem::copy_options::recursive);
    std::atexit([] { std::filesystem::remove_all(work_folder()); });
    return f;
  }();
  return folder;
}

/// Writes the input to `name` in the work folder and returns its path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size,
                                         const char* name) {
  const std::filesystem::path file = work_folder() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::perror("write_input");
    std::abort();
  }
  return file;
}

}  // namespace ascent::fuzz
