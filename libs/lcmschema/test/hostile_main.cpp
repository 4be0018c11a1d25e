// hibre-lcm-hostile TYPE...: for each hibre type, messages that no hibre
// process may choke on, one JSON line each ({"type", "case", "hex"}): a
// random valid message (fixed seed) with each length field (string lengths,
// array sizes) set to 0x7fffffff, the widest positive and negative values of
// its width and one past its value, then the message cut by one byte and with
// one byte more. Only those the guard refuses are printed, so that a process
// test can expect every one to be counted as undecodable. The process test
// of issue 9 (test/runtime/test_hostile_lengths.py) sends them with its own
// LCM sender, as an attacker would.
#include <cstdio>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/error.hpp"
#include "hibre/lcmschema/guard.hpp"
#include "random_value.hpp"
#include "wire_edit.hpp"

namespace {

using hibre::lcmschema::test::Bytes;

std::string hex(const Bytes& b) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (uint8_t c : b) {
    out += digits[c >> 4];
    out += digits[c & 15];
  }
  return out;
}

int print_cases(const hibre::lcmschema::Registry& registry, const std::string& name) {
  namespace ls = hibre::lcmschema;
  const ls::StructType& type = registry.get(name);
  const ls::Guard guard(type);
  std::mt19937_64 rng(7);
  // A value with something in its arrays and strings, so that there are
  // length fields to damage beyond the top-level ones.
  Bytes valid;
  for (int attempt = 0; attempt < 20; ++attempt) {
    Bytes b = ls::encode(type, ls::test::random_value(type, rng));
    if (b.size() > valid.size()) valid = std::move(b);
  }
  int printed = 0;
  const auto emit = [&](const std::string& what, const Bytes& b) {
    if (guard.accepts(b.data(), b.size())) return;
    const nlohmann::json line = {{"type", type.full_name}, {"case", what}, {"hex", hex(b)}};
    std::puts(line.dump().c_str());
    ++printed;
  };
  for (const ls::LengthField& f : ls::length_fields(type, valid.data(), valid.size())) {
    const int64_t widest = f.width == 1 ? 0x7f : f.width == 2 ? 0x7fff : 0x7fffffff;
    for (const int64_t v : {int64_t{0x7fffffff}, widest, -widest - 1, int64_t{-1}, f.value + 1}) {
      Bytes b = valid;
      ls::test::put_be(b, f.offset, f.width, v);
      emit(f.path + " = " + std::to_string(ls::test::get_be(b, f.offset, f.width)), b);
    }
  }
  emit("cut by one byte", Bytes(valid.begin(), valid.end() - 1));
  Bytes longer = valid;
  longer.push_back(0);
  emit("one byte more", longer);
  return printed;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s TYPE...   (hibre types, e.g. request_t image_t)\n", argv[0]);
    return 2;
  }
  const auto registry = hibre::lcmschema::Registry::hibre();
  for (int i = 1; i < argc; ++i) {
    try {
      if (print_cases(registry, argv[i]) == 0) {
        std::fprintf(stderr, "%s: no hostile case refused\n", argv[i]);
        return 1;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", argv[i], e.what());
      return 2;
    }
  }
  return 0;
}
