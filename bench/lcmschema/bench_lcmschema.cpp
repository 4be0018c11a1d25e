// hibre-bench-lcmschema [--json FILE]: how fast the schema codec turns
// camera-sized LCM messages into JSON and back (what `hibre watch` and
// `hibre call` do), against lcm-gen's C++ for the same messages; and what the
// length guard in front of lcm-gen's decoder costs beside that decode.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>

#include <hibre/image_t.hpp>
#include <hibre/request_t.hpp>
#include <schemabench/depth_t.hpp>
#include <schemabench/image_t.hpp>

#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/guard.hpp"
#include "hibre/lcmschema/json_text.hpp"
#include "report/report.hpp"

namespace {

using hibre::bench::Figure;
using hibre::bench::Report;
using Bytes = std::vector<uint8_t>;

// Median wall time of one call, in milliseconds.
double median_ms(const std::function<void()>& work, int runs) {
  std::vector<double> samples;
  work();  // warm caches and allocators
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    samples.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return hibre::bench::median(samples);
}

// Median time of one call in microseconds, timed over `calls` calls (work
// too short for one clock reading: a guard check takes nanoseconds).
double per_call_us(const std::function<void()>& work, int calls, int runs) {
  return 1000 * median_ms([&] {
    for (int i = 0; i < calls; ++i) work();
  }, runs) / calls;
}

template <class T>
Bytes cpp_encode(const T& msg) {
  Bytes out(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

std::string read_text(const char* path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_path;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0 && i + 1 < argc) {
      json_path = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--json FILE]\n", argv[0]);
      return 2;
    }
  }
  const auto registry =
      hibre::lcmschema::Registry::hibre({{"image_t.lcm", read_text(HIBRE_SCHEMA_BENCH_LCM)}});
  const auto& image_type = registry.get("schemabench.image_t");
  const auto& depth_type = registry.get("schemabench.depth_t");
  const auto& request_type = registry.get("hibre.request_t");

  schemabench::image_t image{};
  image.width = 640;
  image.height = 480;
  image.encoding = "rgb8";
  image.size = 640 * 480 * 3;
  image.data.resize(static_cast<size_t>(image.size));
  for (size_t i = 0; i < image.data.size(); ++i) image.data[i] = static_cast<uint8_t>(i * 31 + i / 640);
  const Bytes image_bytes = cpp_encode(image);

  schemabench::depth_t depth{};
  depth.width = 640;
  depth.height = 480;
  depth.n = 640 * 480;
  depth.depth.resize(static_cast<size_t>(depth.n));
  for (size_t i = 0; i < depth.depth.size(); ++i) depth.depth[i] = 0.5f + static_cast<float>(i % 977) / 128;
  const Bytes depth_bytes = cpp_encode(depth);

  hibre::request_t request{};
  request.header.client = "cli";
  request.header.request_id = 12;
  request.service = "GotoPosition";
  request.payload.assign(40, 7);
  request.payload_size = 40;
  const Bytes request_bytes = cpp_encode(request);

  Report report("lcm schema codec (JSON <-> LCM by schema), lcm-gen C++ as anchor");
  nlohmann::json image_json, depth_json, request_json;
  std::string dumped;
  const auto add = [&](const char* name, double value, const char* unit, std::optional<double> anchor,
                       const char* anchor_name, const char* target) {
    report.add(Figure{name, value, unit, anchor, anchor_name, target});
  };

  schemabench::image_t image_cpp;
  const double cpp_image_decode = median_ms(
      [&] { image_cpp.decode(image_bytes.data(), 0, static_cast<int>(image_bytes.size())); }, 50);
  add("decode 640x480 rgb8 image to JSON", median_ms([&] {
        image_json = hibre::lcmschema::decode(image_type, image_bytes);
      }, 50),
      "ms", cpp_image_decode, "lcm-gen C++ decode", "<= 5 ms");
  add("decode + to_text image (what watch prints)", median_ms([&] {
        dumped = hibre::lcmschema::to_text(hibre::lcmschema::decode(image_type, image_bytes));
      }, 30),
      "ms", cpp_image_decode, "lcm-gen C++ decode", "<= 5 ms");
  add("decode + nlohmann dump() image", median_ms([&] {
        dumped = hibre::lcmschema::decode(image_type, image_bytes).dump();
      }, 10),
      "ms", cpp_image_decode, "lcm-gen C++ decode", "");
  const double cpp_image_encode = median_ms([&] { cpp_encode(image); }, 50);
  add("encode image from JSON (base64 data)", median_ms([&] {
        hibre::lcmschema::encode(image_type, image_json);
      }, 50),
      "ms", cpp_image_encode, "lcm-gen C++ encode", "<= 5 ms");

  schemabench::depth_t depth_cpp;
  const double cpp_depth_decode = median_ms(
      [&] { depth_cpp.decode(depth_bytes.data(), 0, static_cast<int>(depth_bytes.size())); }, 30);
  add("decode 640x480 float depth image to JSON", median_ms([&] {
        depth_json = hibre::lcmschema::decode(depth_type, depth_bytes);
      }, 10),
      "ms", cpp_depth_decode, "lcm-gen C++ decode", "");
  add("decode + to_text float depth image", median_ms([&] {
        dumped = hibre::lcmschema::to_text(hibre::lcmschema::decode(depth_type, depth_bytes));
      }, 10),
      "ms", cpp_depth_decode, "lcm-gen C++ decode", "");
  add("encode float depth image from JSON", median_ms([&] {
        hibre::lcmschema::encode(depth_type, depth_json);
      }, 10),
      "ms", median_ms([&] { cpp_encode(depth); }, 30), "lcm-gen C++ encode", "");

  hibre::request_t request_cpp;
  add("decode a request_t to JSON", 1000 * median_ms([&] {
        request_json = hibre::lcmschema::decode(request_type, request_bytes);
      }, 2000),
      "us", 1000 * median_ms([&] {
        request_cpp.decode(request_bytes.data(), 0, static_cast<int>(request_bytes.size()));
      }, 2000),
      "lcm-gen C++ decode", "");
  add("encode a request_t from JSON", 1000 * median_ms([&] {
        hibre::lcmschema::encode(request_type, request_json);
      }, 2000),
      "us", 1000 * median_ms([&] { cpp_encode(request); }, 2000), "lcm-gen C++ encode", "");
  // The guard in front of every lcm-gen decode in hibre (hibre::rt::decode),
  // on what modules decode most: camera frames (10 Hz) and requests.
  hibre::image_t frame{};
  frame.width = 640;
  frame.height = 480;
  frame.size = 640 * 480;
  frame.data.assign(640 * 480, 90);
  const Bytes frame_bytes = cpp_encode(frame);
  const hibre::lcmschema::Guard frame_guard(registry.get("hibre.image_t"));
  const hibre::lcmschema::Guard request_guard(request_type);
  volatile bool accepted = true;
  add("guard a 640x480 gray image_t (lengths only)", per_call_us([&] {
        accepted = accepted && frame_guard.accepts(frame_bytes.data(), frame_bytes.size());
      }, 1000, 50),
      "us", per_call_us([&] {
        hibre::image_t fresh;  // as a module decodes: into a new message
        fresh.decode(frame_bytes.data(), 0, static_cast<int>(frame_bytes.size()));
      }, 20, 50),
      "lcm-gen decode, new msg", "ratio <= 0.05");
  add("guard a request_t (lengths only)", per_call_us([&] {
        accepted = accepted && request_guard.accepts(request_bytes.data(), request_bytes.size());
      }, 10000, 50),
      "us", per_call_us([&] {
        hibre::request_t fresh;
        fresh.decode(request_bytes.data(), 0, static_cast<int>(request_bytes.size()));
      }, 10000, 50),
      "lcm-gen decode, new msg", "<= 0.1 us");
  if (!accepted) {
    std::fprintf(stderr, "the guard refused a valid message\n");
    return 1;
  }
  add("build the registry (parse + link all types)", median_ms([&] {
        hibre::lcmschema::Registry::hibre();
      }, 50),
      "ms", std::nullopt, "", "");
  report.print();
  if (!json_path.empty()) report.write_json(json_path);
  return 0;
}
