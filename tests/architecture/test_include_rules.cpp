// The include rules of docs/architecture.md: every library folder is a layer of the list there,
// and its headers and sources include only their own layer and those below it (so the folders
// have no include cycle). The test reads the list from the document itself, so the two cannot
// drift apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(ASCENT_EXAMPLES_DIR).parent_path();

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The layers of docs/architecture.md, lowest first.
std::vector<std::string> documented_layers() {
  const std::string doc = slurp(kRoot / "docs" / "architecture.md");
  const std::size_t at = doc.find("Layers, lowest first:");
  if (at == std::string::npos) return {};
  const std::size_t end = doc.find("\n\n", at);
  const std::string line = doc.substr(at, end - at);
  std::vector<std::string> layers;
  const std::regex name("`([a-z_]+)`");
  for (std::sregex_iterator it(line.begin(), line.end(), name), e; it != e; ++it)
    layers.push_back((*it)[1]);
  return layers;
}

TEST(IncludeRules, EveryFolderIncludesOnlyItselfAndTheLayersBelowIt) {
  const std::vector<std::string> layers = documented_layers();
  ASSERT_GE(layers.size(), 10u) << "docs/architecture.md lists no layers";
  auto rank = [&](const std::string& folder) {
    const auto it = std::find(layers.begin(), layers.end(), folder);
    return it == layers.end() ? -1 : static_cast<int>(it - layers.begin());
  };
  const std::regex include_line("#include \"ascent/([a-z_]+)/");
  int files = 0, includes = 0;
  for (const char* top : {"include/ascent", "src"}) {
    for (const auto& folder : fs::directory_iterator(kRoot / top)) {
      if (!folder.is_directory()) continue;
      const std::string name = folder.path().filename().string();
      const int own = rank(name);
      EXPECT_GE(own, 0) << top << "/" << name << " is not a layer of docs/architecture.md";
      for (const auto& entry : fs::recursive_directory_iterator(folder.path())) {
        if (!entry.is_regular_file()) continue;
        const std::string text = slurp(entry.path());
        ++files;
        for (std::sregex_iterator it(text.begin(), text.end(), include_line), e; it != e; ++it) {
          ++includes;
          const std::string target = (*it)[1];
          EXPECT_GE(rank(target), 0) << entry.path() << " includes unknown folder " << target;
          EXPECT_LE(rank(target), own)
              << fs::relative(entry.path(), kRoot).string() << " (" << name << ") includes "
              << target << ", a layer above it in docs/architecture.md";
        }
      }
    }
  }
  // NOTE: a scan that found nothing would pass: the library has over 80 files and 150 includes.
  EXPECT_GT(files, 60);
  EXPECT_GT(includes, 100);
}

}  // namespace
