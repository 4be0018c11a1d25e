#include "barn/protocol.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "strict_yaml/error.hpp"

namespace hibre::barn {

using strict_yaml::Error;

Protocol load_protocol(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error({path, 0, 0}, "cannot open BARN meta file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error({path, 0, 0}, std::string("not JSON: ") + e.what());
  }
  Protocol p;
  auto get = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key)) throw Error({path, 0, 0}, std::string("missing key '") + key + "'");
    return j.at(key);
  };
  try {
    const auto& start = get("start");
    const auto& goal = get("goal");
    if (start.size() != 3 || goal.size() != 2)
      throw Error({path, 0, 0}, "'start' needs [x, y, heading] and 'goal' [x, y]");
    p.start = {start[0].get<double>(), start[1].get<double>()};
    p.start_heading = start[2].get<double>();
    p.goal = {goal[0].get<double>(), goal[1].get<double>()};
    p.success_radius = get("success_radius_m").get<double>();
    p.timeout = get("timeout_s").get<double>();
    p.eval_worlds = get("eval_worlds").get<std::vector<int>>();
    p.path_length = get("L_runpy_init_x_-2.25").get<std::vector<double>>();
  } catch (const nlohmann::json::exception& e) {
    throw Error({path, 0, 0}, std::string("wrong type: ") + e.what());
  }
  if (!(p.success_radius > 0) || !(p.timeout > 0))
    throw Error({path, 0, 0}, "'success_radius_m' and 'timeout_s' must be > 0");
  return p;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::success: return "success";
    case Outcome::collision: return "collision";
    case Outcome::timeout: return "timeout";
  }
  return "?";
}

bool decided(const Protocol& p, const TrialState& s, Outcome* outcome) {
  if (s.collided) {
    *outcome = Outcome::collision;
    return true;
  }
  if ((s.position - p.goal).norm() <= p.success_radius) {
    *outcome = Outcome::success;
    return true;
  }
  if (s.time >= p.timeout) {
    *outcome = Outcome::timeout;
    return true;
  }
  return false;
}

double score(bool success, double time, double path_length, double lower_clip) {
  if (!success) return 0;
  const double opt_t = path_length / 2.0;
  return opt_t / std::clamp(time, lower_clip * opt_t, 8 * opt_t);
}

}  // namespace hibre::barn
