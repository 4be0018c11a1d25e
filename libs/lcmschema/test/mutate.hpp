#pragma once
// Damage done to valid encodings by the fuzz tests (of the JSON decoder and
// of the guard in front of lcm-gen's decoder), shared so that both see the
// same kinds of damage.
#include <cstdint>
#include <random>
#include <vector>

namespace hibre::lcmschema::test {

// One random damage: flipped bytes (mostly past the fingerprint), a cut, garbage
// appended, a 4-byte field set to something extreme (0xFF.. or 0x7F..), or
// random bytes after the fingerprint.
std::vector<uint8_t> mutate(std::vector<uint8_t> bytes, std::mt19937_64& rng);

// The fuzz tests' generator: deterministic (default_seed) unless
// HIBRE_FUZZ_SEED=n asks to explore other cases.
std::mt19937_64 fuzz_rng(uint64_t default_seed);

}  // namespace hibre::lcmschema::test
