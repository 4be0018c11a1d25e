// The services every module has (ModuleSpec's kBuiltins): Interface,
// GetParameters, SetParameter and Abort, answered by the Module itself; and
// the dispatch of a request to them or to the spec's own services.
#include <algorithm>
#include <exception>

#include <hibre/abort_t.hpp>
#include <hibre/empty_t.hpp>
#include <hibre/reply_header_t.hpp>
#include <hibre/set_parameter_t.hpp>
#include <hibre/text_t.hpp>

#include "runtime/module.hpp"
#include "safe_text/safe_text.hpp"

namespace hibre::rt {

Outcome Module::run_builtin(const std::string& service, const hibre::request_t& req,
                            std::vector<uint8_t>& out, bool& handled) {
  handled = true;
  const uint8_t* data = req.payload.data();
  const size_t size = req.payload.size();
  auto bad = [&](const char* type) {
    return Outcome::Error(exc::kBadPayload,
                          std::string("payload is not a valid hibre.") + type + " message");
  };
  if (service == "Interface") {
    hibre::empty_t in{};
    if (!decode(data, size, in)) return bad("empty_t");
    hibre::text_t t{};
    t.text = safe_text::dump_json(spec_.interface_json(name_));
    out = encode(t);
    return Outcome::Ok();
  }
  if (service == "GetParameters") {
    hibre::empty_t in{};
    if (!decode(data, size, in)) return bad("empty_t");
    hibre::text_t t{};
    t.text = safe_text::dump_json(spec_.params().values());
    out = encode(t);
    return Outcome::Ok();
  }
  if (service == "SetParameter") {
    hibre::set_parameter_t in{};
    if (!decode(data, size, in)) return bad("set_parameter_t");
    nlohmann::json v = nlohmann::json::parse(in.value_json, nullptr, false);
    if (v.is_discarded())
      return Outcome::Error(exc::kInvalidArgument,
                            "value of '" + in.name + "' is not JSON: " + in.value_json);
    if (auto err = spec_.params().set(in.name, v)) return Outcome::Error(exc::kInvalidArgument, *err);
    out = encode(hibre::empty_t{});
    return Outcome::Ok();
  }
  if (service == "Abort") {
    hibre::abort_t in{};
    if (!decode(data, size, in)) return bad("abort_t");
    if (!in.service.empty() && !spec_.find_service(in.service))
      return Outcome::Error(exc::kInvalidArgument, "no service '" + in.service + "' to abort");
    for (size_t i = 0; i < running_.size();) {
      if (in.service.empty() || running_[i].service->name == in.service) {
        interrupt(running_[i], "aborted by " + req.header.client);
        running_.erase(running_.begin() + static_cast<long>(i));
      } else {
        ++i;
      }
    }
    out = encode(hibre::empty_t{});
    return Outcome::Ok();
  }
  handled = false;
  return Outcome::Ok();
}

void Module::handle_builtin_or_service(const hibre::request_t& req) {
  const std::string& client = req.header.client;
  const int64_t id = req.header.request_id;
  std::vector<uint8_t> out;
  bool handled = false;
  Outcome o = run_builtin(req.service, req, out, handled);
  if (!handled) {
    const ServiceSpec* svc = spec_.find_service(req.service);
    if (!svc) {
      o = Outcome::Error(exc::kUnknownService,
                         "module '" + name_ + "' has no service '" + req.service + "'");
    } else if (svc->is_activity) {
      start_activity(req, *svc);
      return;
    } else {
      // A function that declares interrupts (e.g. Stop) ends those activities first.
      for (size_t i = 0; i < running_.size();) {
        const auto& victims = svc->interrupt_list;
        if (std::find(victims.begin(), victims.end(), running_[i].service->name) != victims.end()) {
          interrupt(running_[i], "interrupted by " + svc->name + " from " + client);
          running_.erase(running_.begin() + static_cast<long>(i));
        } else {
          ++i;
        }
      }
      sync_parameters();
      try {
        o = svc->run_function(ctx_, req.payload.data(), req.payload.size(), out);
      } catch (const std::exception& e) {
        o = Outcome::Error(exc::kInternal, std::string("function threw: ") + e.what());
      }
    }
  }
  if (o.ok)
    reply(client, id, req.service, hibre::reply_header_t::DONE, "", "", std::move(out));
  else
    reply(client, id, req.service, hibre::reply_header_t::ERROR, o.exception, o.message);
}

}  // namespace hibre::rt
