#include "rig.hpp"

#include <hibre/set_parameter_t.hpp>

namespace hibre::rt::testing {

Rig::Rig(ModuleSpec s, ModuleOptions options)
    : spec(std::move(s)), module(spec, bus, options), options_(std::move(options)) {}

int64_t Rig::period_us() const { return static_cast<int64_t>(spec.period_s() * 1e6 + 0.5); }

void Rig::periods(int n) {
  for (int i = 0; i < n; ++i) period_at(utime + period_us());
}

void Rig::period_at(int64_t t) {
  utime = t;
  module.run_period(utime);
  pump();
}

Reply Rig::wait(int64_t id, bool want_final) {
  // memq:// delivers at once: a few rounds are enough; a request that stays
  // unanswered is a failure, not a hang.
  for (int i = 0; i < 200; ++i) {
    pump();
    auto r = client.latest(id);
    if (r && (!want_final || r->final())) return *r;
  }
  ADD_FAILURE() << "no reply to request " << id;
  return {};
}

Reply Rig::set(const std::string& parameter, const std::string& value_json) {
  hibre::set_parameter_t p{};
  p.name = parameter;
  p.value_json = value_json;
  return call("SetParameter", p);
}

std::string Rig::channel_of(const std::string& name) const {
  if (auto it = options_.remap.find(name); it != options_.remap.end()) return it->second;
  for (const auto& in : spec.inputs())
    if (in.name == name) return in.default_channel;
  for (const auto& out : spec.outputs())
    if (out.name == name) return out.default_channel;
  ADD_FAILURE() << "module '" << module.name() << "' has no input or output '" << name << "'";
  return "";
}

}  // namespace hibre::rt::testing
