#include "report/report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace hibre::bench {

void Report::print() const {
  std::printf("%s\n", title_.c_str());
  std::printf("%-44s %14s %-8s %14s %-18s %8s  %s\n", "figure", "value", "unit", "anchor", "anchor is",
              "ratio", "target");
  for (const auto& f : figures_) {
    std::printf("%-44s %14.4g %-8s", f.name.c_str(), f.value, f.unit.c_str());
    if (f.anchor) {
      std::printf(" %14.4g %-18s %8.3f", *f.anchor, f.anchor_name.c_str(),
                  *f.anchor != 0 ? f.value / *f.anchor : NAN);
    } else {
      std::printf(" %14s %-18s %8s", "-", "", "-");
    }
    std::printf("  %s\n", f.target.c_str());
  }
  std::fflush(stdout);
}

void Report::write_json(const std::string& path) const {
  nlohmann::json j;
  j["benchmark"] = title_;
  j["figures"] = nlohmann::json::array();
  for (const auto& f : figures_) {
    nlohmann::json e{{"name", f.name}, {"value", f.value}, {"unit", f.unit}};
    if (f.anchor) {
      e["anchor"] = {{"name", f.anchor_name}, {"value", *f.anchor}};
      e["ratio"] = *f.anchor != 0 ? f.value / *f.anchor : 0.0;
    }
    if (!f.target.empty()) e["target"] = f.target;
    j["figures"].push_back(e);
  }
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write benchmark JSON to '" + path + "'");
  out << j.dump(2) << "\n";
}

double quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return NAN;
  std::sort(samples.begin(), samples.end());
  const double pos = q * static_cast<double>(samples.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, samples.size() - 1);
  return samples[lo] + (pos - static_cast<double>(lo)) * (samples[hi] - samples[lo]);
}

}  // namespace hibre::bench
