#pragma once
// A benchmark's figures: printed as a table and, with --json FILE, written as
// JSON. Each figure has its value and unit and, where there is one, an anchor
// (the same work done by a reference, e.g. ViSP or raw LCM) measured in the
// same run, and the ratio value/anchor.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace hibre::bench {

struct Figure {
  std::string name;                   // e.g. "laser scans per second"
  double value = 0;
  std::string unit;                   // e.g. "scans/s", "us"
  std::optional<double> anchor;       // the reference's value, same run
  std::string anchor_name;            // e.g. "vpImageSimulator"
  std::string target;                 // e.g. ">= 100000", "ratio <= 1.5", for people
};

class Report {
 public:
  explicit Report(std::string title) : title_(std::move(title)) {}
  void add(Figure f) { figures_.push_back(std::move(f)); }
  const std::vector<Figure>& figures() const { return figures_; }
  void print() const;                          // table on stdout
  void write_json(const std::string& path) const;  // throws std::runtime_error on I/O error

 private:
  std::string title_;
  std::vector<Figure> figures_;
};

// Statistics on samples (copies, since they sort). q in [0, 1].
double quantile(std::vector<double> samples, double q);
inline double median(std::vector<double> samples) { return quantile(std::move(samples), 0.5); }

}  // namespace hibre::bench
