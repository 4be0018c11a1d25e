#include "mutate.hpp"

#include <cstdlib>

namespace hibre::lcmschema::test {

using Bytes = std::vector<uint8_t>;

Bytes mutate(Bytes b, std::mt19937_64& rng) {
  switch (rng() % 5) {
    case 0:  // flip a few bytes; keep the fingerprint often, to get past it
      for (int k = 0, n = 1 + static_cast<int>(rng() % 4); k < n && !b.empty(); ++k) {
        const size_t at = b.size() > 8 && rng() % 2 ? 8 + rng() % (b.size() - 8) : rng() % b.size();
        b[at] ^= static_cast<uint8_t>(1 + rng() % 255);
      }
      break;
    case 1:  // cut
      b.resize(rng() % (b.size() + 1));
      break;
    case 2:  // append garbage
      for (int k = 0, n = 1 + static_cast<int>(rng() % 16); k < n; ++k) b.push_back(static_cast<uint8_t>(rng()));
      break;
    case 3:  // a size or length field set to something extreme
      if (b.size() >= 12) {
        const size_t at = 8 + rng() % (b.size() - 11);
        const uint8_t fill = rng() % 2 ? 0xFF : 0x7F;
        for (size_t k = 0; k < 4; ++k) b[at + k] = k == 0 ? fill : static_cast<uint8_t>(rng());
      }
      break;
    default:  // random bytes after a valid fingerprint
      b.resize(8 + rng() % 64);
      for (size_t k = 8; k < b.size(); ++k) b[k] = static_cast<uint8_t>(rng());
      break;
  }
  return b;
}

std::mt19937_64 fuzz_rng(uint64_t default_seed) {
  const char* seed_text = std::getenv("HIBRE_FUZZ_SEED");
  return std::mt19937_64(seed_text != nullptr ? std::strtoull(seed_text, nullptr, 10) : default_seed);
}

}  // namespace hibre::lcmschema::test
