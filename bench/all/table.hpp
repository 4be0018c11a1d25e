#pragma once
// The table of `hibre bench all`: every figure of every benchmark's JSON
// (bench/report: value, unit, anchor, ratio, target) and of the whole
// system's runs, in one Markdown table and one JSON document. Pure: JSON in,
// text out, so it is tested without running anything.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hibre::bench {

struct Section {
  std::string source;   // the benchmark's name ("runtime", "system"...)
  nlohmann::json report;  // its JSON: {"benchmark": title, "figures": [...]}
};

// The sections as one JSON document: {"sections": [{"source", "benchmark", "figures"}...]}.
nlohmann::json combine(const std::vector<Section>& sections);

// The same as a Markdown table: one row per figure, with its source.
std::string to_markdown(const nlohmann::json& combined, const std::string& title);

// The whole system's figures from the summary.json of mission runs: the
// real-time factor of each, the log's bytes per simulated second, the peak
// resident size of each module process; `figures` is bench/report's array.
nlohmann::json mission_figures(const std::string& mission, const nlohmann::json& summary);

}  // namespace hibre::bench
