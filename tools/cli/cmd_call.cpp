// hibre call MODULE SERVICE [JSON]: sends a request, prints the final reply as
// JSON. Exit 0 on DONE, 3 on ERROR (exception on stderr), 4 on timeout, 5 when
// INTERRUPTED, 2 on bad usage (bad JSON, a field of the wrong type).
#include <cstdio>

#include <hibre/empty_t.hpp>

#include "cli/cli_common.hpp"
#include "safe_text/safe_text.hpp"
#include "hibre/lcmschema/decoder.hpp"
#include "hibre/lcmschema/encoder.hpp"
#include "hibre/lcmschema/error.hpp"

namespace hibre::cli {

namespace {

struct Args {
  std::string module, service, json = "{}", url, client;
  double timeout = 5.0;
  bool verbose = false;
};

int run(const Args& a) {
  const std::string what = safe_text::printable(a.module + "." + a.service);
  auto input = nlohmann::json::parse(a.json, nullptr, false);
  if (input.is_discarded()) {
    std::fprintf(stderr, "hibre call: %s: the input is not valid JSON: %s\n", what.c_str(),
                 a.json.c_str());
    return kUsage;
  }
  rt::Bus bus(a.url);
  rt::Client client(bus, a.client.empty() ? "" : a.client);
  const int64_t start = rt::wall_utime();
  auto left = [&] { return a.timeout - static_cast<double>(rt::wall_utime() - start) * 1e-6; };

  auto iface = fetch_interface(client, a.module, a.timeout);
  if (!iface) {
    std::fprintf(stderr, "hibre call: %s: no answer from module '%s' within %.1f s\n",
                 what.c_str(), a.module.c_str(), a.timeout);
    return kTimeout;
  }
  std::vector<uint8_t> payload;
  std::string output_type;
  if (const auto* svc = find_service(*iface, a.service)) {
    output_type = (*svc)["output"];
    try {
      std::vector<std::string> defaulted;
      payload = lcmschema::encode(registry(), (*svc)["input"].get<std::string>(), input, &defaulted);
      if (a.verbose && !defaulted.empty())
        for (const auto& d : defaulted) std::fprintf(stderr, "hibre call: %s defaults to zero\n", d.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hibre call: %s: input %s: %s\n", what.c_str(),
                   (*svc)["input"].get<std::string>().c_str(), e.what());
      return kUsage;
    }
  } else {
    // Not in the interface: ask anyway, so that the module itself answers
    // (unknown_service), as it would to any client.
    payload = rt::encode(hibre::empty_t{});
  }
  rt::Reply r = client.call(a.module, a.service, payload, std::max(0.0, left()),
                            [&](const rt::Reply&) {
                              if (a.verbose) std::fprintf(stderr, "hibre call: %s ACCEPTED\n", what.c_str());
                            });
  nlohmann::json out{{"module", a.module}, {"service", a.service}, {"status", rt::to_string(r.status)}};
  switch (r.status) {
    case rt::Reply::Status::Done: {
      nlohmann::json value;
      try {
        value = lcmschema::decode(registry().get(output_type), r.payload.data(), r.payload.size());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "hibre call: %s: DONE, but its output is not a %s: %s\n", what.c_str(),
                     output_type.c_str(), e.what());
        return kFailed;
      }
      out["output"] = value;
      std::printf("%s\n", safe_text::dump_json(out, 2).c_str());
      return kOk;
    }
    case rt::Reply::Status::Error:
      out["exception"] = r.exception;
      out["message"] = r.message;
      std::printf("%s\n", safe_text::dump_json(out, 2).c_str());
      std::fprintf(stderr, "hibre call: %s: ERROR %s: %s\n", what.c_str(),
                   safe_text::printable(r.exception).c_str(), safe_text::printable(r.message).c_str());
      return kError;
    case rt::Reply::Status::Interrupted:
      out["message"] = r.message;
      std::printf("%s\n", safe_text::dump_json(out, 2).c_str());
      std::fprintf(stderr, "hibre call: %s: INTERRUPTED: %s\n", what.c_str(),
                   safe_text::printable(r.message).c_str());
      return kInterrupted;
    default:
      std::fprintf(stderr, "hibre call: %s: timeout: %s\n", what.c_str(), r.message.c_str());
      return kTimeout;
  }
}

}  // namespace

void add_call(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand(
      "call", "send a request to a module and print its final reply as JSON\n"
              "exit: 0 DONE, 3 ERROR, 4 timeout, 5 INTERRUPTED, 2 bad usage");
  auto a = std::make_shared<Args>();
  sub->add_option("MODULE", a->module, "module name")->required();
  sub->add_option("SERVICE", a->service, "service name (see: hibre list MODULE)")->required();
  sub->add_option("JSON", a->json, "the input as JSON; missing fields are zero")->capture_default_str();
  sub->add_option("--timeout", a->timeout, "seconds to wait for the final reply")->capture_default_str();
  sub->add_option("--client", a->client, "client name in the request (default client-<pid>)");
  sub->add_flag("-v,--verbose", a->verbose, "say when the request is ACCEPTED");
  sub->add_option("--lcm-url", a->url, "LCM URL (default: $HIBRE_LCM_URL or hibre's)");
  sub->callback([&result, a] { result = run(*a); });
}

}  // namespace hibre::cli
