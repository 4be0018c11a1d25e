// hibre watch CHANNEL: decodes every message on a channel (or an LCM regular
// expression of channels) by its fingerprint and prints it as a JSON line.
#include <cstdio>

#include "cli/cli_common.hpp"
#include "safe_text/safe_text.hpp"
#include "hibre/lcmschema/decoder.hpp"

namespace hibre::cli {

namespace {

struct Args {
  std::string channel, url;
  int count = 0;
  double timeout = 0;
  bool pretty = false;
};

int run(const Args& a) {
  rt::Bus bus(a.url);
  int seen = 0;
  bus.subscribe(a.channel, [&](const rt::Message& m) {
    if (a.count > 0 && seen >= a.count) return;
    nlohmann::json line{{"channel", m.channel}, {"recv_utime", m.recv_utime}};
    try {
      auto d = lcmschema::decode_any(registry(), m.data, m.size);
      line["type"] = d.type->full_name;
      line["value"] = std::move(d.value);
    } catch (const std::exception& e) {
      line["error"] = e.what();
      line["size"] = m.size;
    }
    std::printf("%s\n", a.pretty ? safe_text::dump_json(line, 2).c_str() : safe_text::dump_json(line).c_str());
    std::fflush(stdout);
    ++seen;
  }, 10000);  // a burst (e.g. a lockstep run) must not be dropped while we print
  // Subscribed from here on: say so, so that a script can wait for it.
  std::fprintf(stderr, "hibre watch: listening on %s\n", a.channel.c_str());
  const int64_t start = rt::wall_utime();
  while (a.count == 0 || seen < a.count) {
    if (a.timeout > 0 && static_cast<double>(rt::wall_utime() - start) * 1e-6 > a.timeout) break;
    bus.handle(50);
  }
  if (a.count > 0 && seen < a.count) {
    std::fprintf(stderr, "hibre watch: %d of %d messages on '%s' within %.1f s\n", seen, a.count,
                 a.channel.c_str(), a.timeout);
    return kTimeout;
  }
  return kOk;
}

}  // namespace

void add_watch(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand("watch", "decode and print the messages of a channel (a poster)");
  auto a = std::make_shared<Args>();
  sub->add_option("CHANNEL", a->channel, "channel or LCM regex, e.g. HIBRE/example/state")->required();
  sub->add_option("-n,--count", a->count, "exit after this many messages (exit 4 if fewer came)");
  sub->add_option("--timeout", a->timeout, "give up after this many seconds (0: never)");
  sub->add_flag("--pretty", a->pretty, "indented JSON");
  sub->add_option("--lcm-url", a->url, "LCM URL (default: $HIBRE_LCM_URL or hibre's)");
  sub->callback([&result, a] { result = run(*a); });
}

}  // namespace hibre::cli
