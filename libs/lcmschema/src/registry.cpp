#include "hibre/lcmschema/registry.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <unordered_map>

#include "hibre/lcmschema/error.hpp"
#include "hibre/lcmschema/fingerprint.hpp"
#include "hibre/lcmschema/parser.hpp"

namespace hibre::lcmschema {

namespace {

std::string where(const StructType& t, int line) { return t.file + ":" + std::to_string(line); }

std::string short_name_of(std::string_view full_name) {
  const size_t dot = full_name.rfind('.');
  return std::string(dot == std::string_view::npos ? full_name : full_name.substr(dot + 1));
}

// The C spellings people reach for first.
std::string primitive_hint(std::string_view name) {
  static const std::map<std::string, std::string, std::less<>> hints = {
      {"int", "int32_t"},    {"long", "int64_t"},     {"short", "int16_t"}, {"char", "int8_t"},
      {"bool", "boolean"},   {"uint8_t", "byte"},     {"float32", "float"}, {"float64", "double"},
      {"int8", "int8_t"},    {"int16", "int16_t"},    {"int32", "int32_t"}, {"int64", "int64_t"},
  };
  const auto it = hints.find(short_name_of(name));
  return it == hints.end() ? "" : " (did you mean " + it->second + "?)";
}

// Sizes saturate here: far beyond any buffer, and sums of two stay in range.
constexpr int64_t kSizeCap = std::numeric_limits<int64_t>::max() / 4;

int64_t saturating_mul(int64_t a, int64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > kSizeCap / b ? kSizeCap : std::min(a * b, kSizeCap);
}

}  // namespace

Registry::Registry(const std::vector<lcmdefs::Source>& sources) {
  for (const auto& source : sources) {
    for (auto& parsed : parse_lcm(source.text, source.file)) {
      const auto it = by_full_name_.find(parsed.full_name);
      if (it != by_full_name_.end())
        throw SchemaError(where(parsed, parsed.line) + ": struct " + parsed.full_name +
                          " already declared at " + where(*it->second, it->second->line));
      owned_.push_back(std::make_unique<StructType>(std::move(parsed)));
      const StructType* t = owned_.back().get();
      by_full_name_.emplace(t->full_name, t);
      by_short_name_.emplace(t->name, t);
    }
  }
  link();
  check_finite_sizes();
  compute_sizes_and_fingerprints();
  for (const auto& [name, t] : by_full_name_) sorted_.push_back(t);
}

Registry Registry::hibre(const std::vector<lcmdefs::Source>& extra) {
  std::vector<lcmdefs::Source> sources = lcmdefs::all();
  sources.insert(sources.end(), extra.begin(), extra.end());
  return Registry(sources);
}

void Registry::link() {
  for (auto& t : owned_) {
    for (auto& m : t->members) {
      if (m.kind != Kind::Struct) continue;
      const auto it = by_full_name_.find(m.type_name);
      if (it != by_full_name_.end()) {
        m.struct_type = it->second;
        continue;
      }
      std::string hint = primitive_hint(m.type_name);
      const auto [lo, hi] = by_short_name_.equal_range(short_name_of(m.type_name));
      for (auto s = lo; s != hi; ++s) {
        hint += (s == lo ? " (did you mean " : " or ") + s->second->full_name;
        if (std::next(s) == hi) hint += "?)";
      }
      throw SchemaError(where(*t, m.line) + ": unknown type '" + m.type_name + "' of member " +
                        t->name + "." + m.name + hint);
    }
  }
}

// A struct member without a variable dimension is always present, so a type
// reaching itself through such members only would be infinitely large.
// lcm-gen does not check this; its C++ would not compile.
void Registry::check_finite_sizes() const {
  enum class Mark { Unseen, OnPath, Done };
  std::unordered_map<const StructType*, Mark> marks;
  std::vector<std::string> path;
  std::function<void(const StructType&)> visit = [&](const StructType& t) {
    marks[&t] = Mark::OnPath;
    for (const auto& m : t.members) {
      if (m.kind != Kind::Struct) continue;
      if (std::any_of(m.dims.begin(), m.dims.end(), [](const Dimension& d) { return d.variable; }))
        continue;
      path.push_back(t.name + "." + m.name);
      const Mark mark = marks[m.struct_type];
      if (mark == Mark::OnPath) {
        std::string chain;
        for (const auto& p : path) chain += (chain.empty() ? "" : " -> ") + p;
        throw SchemaError(where(t, m.line) + ": " + m.struct_type->full_name +
                          " contains itself with no variable-size array on the way (" + chain +
                          "): its size would be infinite");
      }
      if (mark == Mark::Unseen) visit(*m.struct_type);
      path.pop_back();
    }
    marks[&t] = Mark::Done;
  };
  for (const auto& t : owned_) {
    if (marks[t.get()] == Mark::Unseen) visit(*t);
  }
}

void Registry::compute_sizes_and_fingerprints() {
  // Minimum sizes follow the always-present members, acyclic by now; a member
  // with a variable dimension may be empty and adds nothing.
  std::unordered_map<const StructType*, int64_t> memo;
  std::function<int64_t(const StructType&)> min_size = [&](const StructType& t) -> int64_t {
    const auto it = memo.find(&t);
    if (it != memo.end()) return it->second;
    int64_t total = 0;
    for (const auto& m : t.members) {
      int64_t count = 1;
      for (const auto& d : m.dims) count = saturating_mul(count, d.variable ? 0 : d.fixed_size);
      if (count == 0) continue;
      int64_t each = 0;
      if (m.kind == Kind::Struct) {
        each = min_size(*m.struct_type);
      } else if (m.kind == Kind::String) {
        each = 5;  // int32 length, then at least the terminating NUL
      } else {
        each = wire_size(m.kind);
      }
      total = std::min(total + saturating_mul(count, each), kSizeCap);
    }
    memo[&t] = total;
    return total;
  };
  for (auto& t : owned_) {
    t->min_encoded_size = min_size(*t);
    t->fingerprint = fingerprint(*t);
    by_fingerprint_.emplace(t->fingerprint, t.get());
  }
}

const StructType* Registry::find(std::string_view name) const {
  const auto full = by_full_name_.find(name);
  if (full != by_full_name_.end()) return full->second;
  const auto [lo, hi] = by_short_name_.equal_range(name);
  if (lo == hi) return nullptr;
  if (std::next(lo) == hi) return lo->second;
  std::string names;
  for (auto it = lo; it != hi; ++it) names += (names.empty() ? "" : ", ") + it->second->full_name;
  throw LookupError("type name '" + std::string(name) + "' is ambiguous: " + names);
}

const StructType& Registry::get(std::string_view name) const {
  if (const StructType* t = find(name)) return *t;
  // Near names: those that contain what was asked, or are contained in it.
  std::string near;
  for (const StructType* t : sorted_) {
    if (t->full_name.find(name) != std::string::npos ||
        (!t->name.empty() && name.find(t->name) != std::string_view::npos))
      near += (near.empty() ? "" : ", ") + t->full_name;
  }
  throw LookupError("unknown LCM type '" + std::string(name) + "'" +
                    (near.empty() ? " (" + std::to_string(sorted_.size()) + " types known)"
                                  : "; did you mean " + near + "?"));
}

std::vector<const StructType*> Registry::by_fingerprint(int64_t fingerprint) const {
  std::vector<const StructType*> found;
  const auto [lo, hi] = by_fingerprint_.equal_range(fingerprint);
  for (auto it = lo; it != hi; ++it) found.push_back(it->second);
  std::sort(found.begin(), found.end(),
            [](const StructType* a, const StructType* b) { return a->full_name < b->full_name; });
  return found;
}

}  // namespace hibre::lcmschema
