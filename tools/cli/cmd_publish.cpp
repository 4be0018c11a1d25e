// hibre publish CHANNEL TYPE [JSON]: encodes JSON as any hibre type and
// publishes it once (for tests and debugging, like a hand-made poster).
#include <cstdio>

#include "cli/cli_common.hpp"
#include "hibre/lcmschema/encoder.hpp"

namespace hibre::cli {

void add_publish(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand("publish", "publish one message of a hibre type, given as JSON");
  auto channel = std::make_shared<std::string>();
  auto type = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>("{}");
  auto url = std::make_shared<std::string>();
  sub->add_option("CHANNEL", *channel, "channel")->required();
  sub->add_option("TYPE", *type, "type, e.g. hibre.example_move_t or example_move_t")->required();
  sub->add_option("JSON", *json, "the value; missing fields are zero")->capture_default_str();
  sub->add_option("--lcm-url", *url, "LCM URL (default: $HIBRE_LCM_URL or hibre's)");
  sub->callback([&result, channel, type, json, url] {
    auto value = nlohmann::json::parse(*json, nullptr, false);
    if (value.is_discarded()) {
      std::fprintf(stderr, "hibre publish: not valid JSON: %s\n", json->c_str());
      result = kUsage;
      return;
    }
    std::vector<uint8_t> bytes;
    try {
      bytes = lcmschema::encode(registry(), *type, value);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hibre publish: %s: %s\n", type->c_str(), e.what());
      result = kUsage;
      return;
    }
    rt::Bus bus(*url);
    bus.publish(*channel, bytes.data(), bytes.size());
    result = kOk;
  });
}

}  // namespace hibre::cli
