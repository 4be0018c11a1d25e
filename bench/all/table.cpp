#include "all/table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace hibre::bench {

using nlohmann::json;

json combine(const std::vector<Section>& sections) {
  json out = {{"sections", json::array()}};
  for (const auto& s : sections)
    out["sections"].push_back({{"source", s.source},
                               {"benchmark", s.report.value("benchmark", s.source)},
                               {"figures", s.report.value("figures", json::array())}});
  return out;
}

namespace {
std::string number(const json& v) {
  if (!v.is_number()) return "-";
  const double d = v.get<double>();
  char buf[32];
  std::snprintf(buf, sizeof buf, std::fabs(d) >= 1e5 || (d != 0 && std::fabs(d) < 1e-3) ? "%.3g" : "%.4g", d);
  return buf;
}
// A cell may not hold a pipe or a newline.
std::string cell(std::string s) {
  for (auto& c : s)
    if (c == '|' || c == '\n') c = ' ';
  return s;
}
}  // namespace

std::string to_markdown(const json& combined, const std::string& title) {
  std::ostringstream md;
  md << "# " << title << "\n\n";
  md << "| source | figure | value | unit | anchor | anchor is | ratio | target |\n";
  md << "|---|---|---:|---|---:|---|---:|---|\n";
  for (const auto& s : combined.at("sections"))
    for (const auto& f : s.at("figures")) {
      const json anchor = f.value("anchor", json::object());
      md << "| " << cell(s.value("source", "")) << " | " << cell(f.value("name", "")) << " | "
         << number(f.value("value", json())) << " | " << cell(f.value("unit", "")) << " | "
         << number(anchor.value("value", json())) << " | " << cell(anchor.value("name", "")) << " | "
         << number(f.value("ratio", json())) << " | " << cell(f.value("target", "")) << " |\n";
    }
  return md.str();
}

json mission_figures(const std::string& mission, const json& summary) {
  json figs = json::array();
  const auto add = [&](const std::string& name, const json& value, const std::string& unit,
                       const std::string& target) {
    if (!value.is_number()) return;
    json f = {{"name", name}, {"value", value}, {"unit", unit}};
    if (!target.empty()) f["target"] = target;
    figs.push_back(std::move(f));
  };
  const bool ok = summary.value("success", false);
  add(mission + (ok ? "" : " (FAILED)") + ": real-time factor, lockstep", summary.value("real_time_factor", json()),
      "x", mission == "fig14" ? ">= 30" : "");
  const json log = summary.value("log", json::object());
  add(mission + ": log bytes per simulated second", log.value("bytes_per_sim_s", json()), "B/s",
      "<= 500000");
  for (const auto& m : summary.value("modules", json::array()))
    add(mission + ": peak resident size of " + m.value("name", "?"), m.value("peak_rss_mb", json()), "MB",
        "< 30");
  return figs;
}

}  // namespace hibre::bench
