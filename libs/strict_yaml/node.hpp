#pragma once
// Strict reading of one YAML node, wherever it sits (a map's value, a list's
// item, a policy written as a scalar): the conversions that say what was
// expected, and the one form of every message, "file:line:col: path: what",
// where `path` names the value as a user finds it in the file
// ("tasks[2].timeout_s", "robot.start.x"; empty for the whole document).
#include <cstdint>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "strict_yaml/error.hpp"

namespace hibre::strict_yaml {

// "a map", "a list", "a scalar", "nothing (null)", "nothing": for messages.
const char* type_name(const YAML::Node& node);

// "path: what", or "what" alone when path is empty (the whole document).
std::string at_path(const std::string& path, const std::string& what);
// Throws the Error "file:line:col: path: what" at `node`.
[[noreturn]] void fail(const YAML::Node& node, const std::string& file, const std::string& path,
                       const std::string& what);

// Scalar conversions. Numbers and booleans must be written plain (a quoted
// "20" is a string, as YAML says): a number must be finite, an integer fit
// in 64 bits; booleans are true/false (True, TRUE, False, FALSE).
std::string as_string(const YAML::Node& node, const std::string& file, const std::string& path);
double as_number(const YAML::Node& node, const std::string& file, const std::string& path);
int64_t as_integer(const YAML::Node& node, const std::string& file, const std::string& path);
bool as_bool(const YAML::Node& node, const std::string& file, const std::string& path);

// The known word closest to `word` (a prefix of it, or within a few edits):
// a likely typo; empty when none is close.
std::string nearest(const std::string& word, const std::vector<std::string>& known);
// " (did you mean 'x'?)" for the nearest known word, or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& known);
// "a, b, c".
std::string joined(const std::vector<std::string>& words);

}  // namespace hibre::strict_yaml
