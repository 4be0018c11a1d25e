#include "runtime/message_guard.hpp"

#include <spdlog/spdlog.h>
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <hibre/lcmschema/registry.hpp>

namespace hibre::rt {

size_t type_size_limit(const lcmschema::StructType& type) {
  // utime, width, height, size, a format name (a PNG is never much larger
  // than the raw pixels it holds)
  if (type.full_name == "hibre.image_t") return 8 + 20 + kMaxImageFormat + kMaxImagePixels;
  if (type.full_name == "hibre.request_t") return kMaxRequestSize;
  const auto largest = lcmschema::max_encoded_size(type);
  return largest ? std::min(*largest, kDefaultTypeLimit) : kDefaultTypeLimit;
}

const lcmschema::Guard& guard_for(int64_t fingerprint, const char* type_name) {
  // Built once per process, on the first decode of each type; the guards
  // point into the registry, which lives as long as the process.
  static const lcmschema::Registry registry = lcmschema::Registry::hibre();
  static std::mutex mutex;
  static std::map<int64_t, std::unique_ptr<lcmschema::Guard>> guards;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& guard = guards[fingerprint];
  if (!guard) {
    // Types with the same fingerprint have the same layout: any one will do.
    const auto types = registry.by_fingerprint(fingerprint);
    if (types.empty()) {
      spdlog::critical("hibre: no schema for the LCM type {} (fingerprint {:#018x}): every type hibre "
                       "decodes must be in lcmtypes/",
                       type_name, static_cast<uint64_t>(fingerprint));
      std::abort();
    }
    guard = std::make_unique<lcmschema::Guard>(*types.front(), type_size_limit(*types.front()));
  }
  return *guard;
}

}  // namespace hibre::rt
