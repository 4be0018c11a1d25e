#include "run/run_paths.hpp"

#include <filesystem>

namespace hibre::supervisor {

std::string default_out_dir(const std::string& root, const std::string& mission,
                            const std::tm& t) {
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &t);
  return (std::filesystem::path(root) / "runs" / (mission + "-" + stamp)).string();
}

std::string unique_dir(const std::string& dir,
                       const std::function<bool(const std::string&)>& exists) {
  if (!exists(dir)) return dir;
  for (int n = 2;; ++n) {
    const std::string candidate = dir + "-" + std::to_string(n);
    if (!exists(candidate)) return candidate;
  }
}

}  // namespace hibre::supervisor
