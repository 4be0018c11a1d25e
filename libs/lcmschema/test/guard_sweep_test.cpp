// The guard against lcm-gen's own decoder, for every generated type (hibre's
// lcmtypes and the test types): each length field of random valid messages
// set to hostile values, every truncation, and a fuzz loop. Whatever the
// guard accepts, lcm-gen decodes whole, without throwing, allocating a small
// multiple of the message's size; the JSON decoder (bounds-checked on its
// own) agrees with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cstdio>

#include "guard_cases.hpp"
#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/error.hpp"
#include "hibre/lcmschema/guard.hpp"
#include "mutate.hpp"
#include "random_value.hpp"
#include "test_registry.hpp"

namespace hibre::lcmschema {
namespace {

using test::Bytes;
using test::TypeCase;

struct Tally {
  size_t accepted = 0, refused = 0;
  double worst_ratio = 0;  // allocated / size, over accepted messages
  // What lcm-gen alone did with refused messages (run in a child process).
  size_t isolated = 0, crashed = 0, threw = 0;
};

// The JSON decoder's verdict: it checks every read itself.
std::string json_error(const StructType& t, const Bytes& b) {
  try {
    decode(t, b);
    return "";
  } catch (const DecodeError& e) {
    return e.what();
  }
}

// How lcm-gen may be run on a message the guard refused.
enum class Refused {
  Skip,       // not at all (fuzzed: too many to isolate each)
  InProcess,  // in this process: every length it holds is a valid message's
  Isolated,   // in a child process: its lengths may be anything
};

// The properties, for one message: the guard's two answers agree; what it
// accepts lcm-gen reads whole within the allocation bound, and the JSON
// decoder too (unless a string lacks its NUL, which only JSON refuses); what it
// refuses the JSON decoder refuses, and lcm-gen does not read whole either
// (except for a negative size that no element reaches, refused on purpose).
void check(const TypeCase& c, const StructType& t, const Bytes& b, Refused run, Tally& tally,
           const std::string& what) {
  const Guard guard(t);
  const bool accepted = guard.accepts(b.data(), b.size());
  const std::string why = guard.explain(b.data(), b.size());
  ASSERT_EQ(accepted, why.empty()) << what;
  const std::string json_why = json_error(t, b);
  if (accepted) {
    ++tally.accepted;
    const test::CppDecode cpp = c.decode(b);
    ASSERT_TRUE(cpp.whole(b.size())) << what << ": lcm-gen threw " << cpp.threw << ", read "
                                     << cpp.returned << " of " << b.size();
    ASSERT_LE(cpp.allocated, test::allocation_bound(b.size())) << what;
    tally.worst_ratio = std::max(tally.worst_ratio, static_cast<double>(cpp.allocated) / b.size());
    EXPECT_TRUE(json_why.empty() || json_why.find("does not end with a NUL") != std::string::npos)
        << what << ": " << json_why;
    return;
  }
  ++tally.refused;
  EXPECT_FALSE(json_why.empty()) << what << ": the guard refused (" << why << "), JSON did not";
  bool whole = false;
  if (run == Refused::InProcess) {
    whole = c.decode(b).whole(b.size());
  } else if (run == Refused::Isolated) {
    const test::Isolated r = c.decode_isolated(b);
    ++tally.isolated;
    tally.crashed += r == test::Isolated::Crashed;
    tally.threw += r == test::Isolated::Threw;
    whole = r == test::Isolated::Whole;
  }
  if (whole) {
    EXPECT_NE(why.find("negative array size"), std::string::npos) << what << ": " << why;
  }
}

std::vector<int64_t> hostile_values(const LengthField& f) {
  return {INT32_MAX, INT32_MAX - 1, INT32_MIN, -1, 0, 1, f.value - 1, f.value + 1, 2 * f.value + 1,
          f.width == 1 ? 0x7f : 0x7fff, f.width == 1 ? -0x80 : -0x8000, INT64_MAX, INT64_MIN};
}

TEST(LcmGuardSweep, EveryLengthFieldOfEveryTypeSetHostile) {
  auto rng = test::fuzz_rng(9);
  Tally tally;
  size_t fields = 0;
  for (const TypeCase& c : test::type_cases()) {
    const StructType& t = test::test_registry().get(c.name);
    for (int sample = 0; sample < 6; ++sample) {
      const Bytes valid = encode(t, test::random_value(t, rng));
      check(c, t, valid, Refused::InProcess, tally, std::string(c.name) + " as encoded");
      for (const LengthField& f : length_fields(t, valid.data(), valid.size())) {
        ++fields;
        for (const int64_t v : hostile_values(f)) {
          Bytes b = valid;
          test::put_be(b, f.offset, f.width, v);
          const int64_t written = test::get_be(b, f.offset, f.width);
          // The first samples' cases also go to lcm-gen alone, in a child.
          check(c, t, b, sample < 3 ? Refused::Isolated : Refused::Skip, tally,
                std::string(c.name) + " " + f.path + " = " + std::to_string(written));
          // Never read: a string shorter than its NUL or longer than the
          // message, a negative count (the 2 GB ones are checked in check()).
          if (f.is_string ? written < 1 || written > static_cast<int64_t>(b.size()) : written < 0) {
            EXPECT_FALSE(Guard(t).accepts(b.data(), b.size())) << c.name << " " << f.path << " = " << written;
          }
        }
      }
    }
  }
  std::printf("%zu length fields, %zu messages accepted, %zu refused; lcm-gen allocated at most %.1f x the size\n"
              "refused messages given to lcm-gen alone: %zu, of which it crashed on %zu and threw on %zu\n",
              fields, tally.accepted, tally.refused, tally.worst_ratio, tally.isolated, tally.crashed, tally.threw);
  EXPECT_GT(fields, 100u);
  EXPECT_GT(tally.refused, tally.accepted);
}

TEST(LcmGuardSweep, EveryTruncationIsRefused) {
  auto rng = test::fuzz_rng(10);
  Tally tally;
  for (const TypeCase& c : test::type_cases()) {
    const StructType& t = test::test_registry().get(c.name);
    for (int sample = 0; sample < 3; ++sample) {
      const Bytes valid = encode(t, test::random_value(t, rng));
      for (size_t cut = 0; cut < valid.size(); ++cut) {
        const Bytes b(valid.begin(), valid.begin() + static_cast<long>(cut));
        ASSERT_FALSE(Guard(t).accepts(b.data(), b.size())) << c.name << " cut at " << cut;
        check(c, t, b, Refused::InProcess, tally, std::string(c.name) + " cut at " + std::to_string(cut));
      }
    }
  }
  EXPECT_EQ(tally.accepted, 0u);
}

TEST(LcmGuardSweep, FuzzedMessagesAgainstLcmGen) {
  auto rng = test::fuzz_rng(11);
  Tally tally;
  for (const TypeCase& c : test::type_cases()) {
    const StructType& t = test::test_registry().get(c.name);
    for (int sample = 0; sample < 6; ++sample) {
      const Bytes valid = encode(t, test::random_value(t, rng));
      for (int i = 0; i < 150; ++i) {
        // Damage of unknown lengths: lcm-gen runs only on what the guard accepts.
        check(c, t, test::mutate(valid, rng), Refused::Skip, tally, std::string(c.name) + " fuzzed");
      }
    }
  }
  std::printf("fuzz: %zu accepted, %zu refused; lcm-gen allocated at most %.1f x the size\n",
              tally.accepted, tally.refused, tally.worst_ratio);
  EXPECT_GT(tally.accepted, 0u);
  EXPECT_GT(tally.refused, 0u);
}

}  // namespace
}  // namespace hibre::lcmschema
