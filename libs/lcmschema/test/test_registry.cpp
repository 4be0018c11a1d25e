#include "test_registry.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hibre::lcmschema::test {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<lcmdefs::Source> test_sources() {
  std::vector<lcmdefs::Source> sources;
  for (const auto& entry : std::filesystem::directory_iterator(HIBRE_SCHEMA_TEST_LCM_DIR)) {
    if (entry.path().extension() == ".lcm")
      sources.push_back({entry.path().filename().string(), read_file(entry.path().string())});
  }
  std::sort(sources.begin(), sources.end(),
            [](const auto& a, const auto& b) { return a.file < b.file; });
  return sources;
}

const Registry& test_registry() {
  static const Registry registry = Registry::hibre(test_sources());
  return registry;
}

}  // namespace hibre::lcmschema::test
