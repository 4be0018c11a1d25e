#include "cli/cli_common.hpp"

#include "safe_text/safe_text.hpp"

#include <unistd.h>

#include <climits>

#include <hibre/empty_t.hpp>
#include <hibre/text_t.hpp>

namespace hibre::cli {

const lcmschema::Registry& registry() {
  static const lcmschema::Registry r = lcmschema::Registry::hibre();
  return r;
}

std::optional<nlohmann::json> fetch_interface(rt::Client& client, const std::string& module,
                                              double timeout_s) {
  rt::Reply r = client.call(module, "Interface", rt::encode(hibre::empty_t{}), timeout_s);
  if (r.status != rt::Reply::Status::Done) return std::nullopt;
  hibre::text_t t{};
  if (!rt::decode(r.payload.data(), r.payload.size(), t)) return std::nullopt;
  // A module that is not on this runtime may send any bytes: read what is JSON.
  auto j = nlohmann::json::parse(safe_text::valid_utf8(t.text), nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

const nlohmann::json* find_service(const nlohmann::json& interface, const std::string& service) {
  for (const auto& s : interface["services"])
    if (s["name"] == service) return &s;
  return nullptr;
}

std::string bin_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string p(buf, static_cast<size_t>(n));
  return p.substr(0, p.rfind('/'));
}

}  // namespace hibre::cli
