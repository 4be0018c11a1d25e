#pragma once
// Every known LCM type, parsed from .lcm texts, linked and fingerprinted:
// what lets the CLI and the supervisor handle a type they know only by name
// or by the fingerprint at the head of a message (as lcm-spy does).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hibre/lcmdefs.hpp"
#include "hibre/lcmschema/schema.hpp"

namespace hibre::lcmschema {

class Registry {
 public:
  // Parses and links all sources together (a type may use one declared in
  // another source, in any order). Throws SchemaError "file:line: what" on a
  // parse error, a duplicate type, an unknown member type, or a type that
  // contains itself without a variable-size array in between (infinite size).
  explicit Registry(const std::vector<lcmdefs::Source>& sources);

  // hibre's own types (hibre::lcmdefs::all(), i.e. every lcmtypes/*.lcm) and
  // `extra` sources, e.g. a user's types.
  static Registry hibre(const std::vector<lcmdefs::Source>& extra = {});

  Registry(Registry&&) = default;
  Registry& operator=(Registry&&) = default;
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // By full name ("hibre.request_t") or short name ("request_t"). nullptr when
  // unknown; throws LookupError when a short name is declared in several
  // packages (the message lists them).
  const StructType* find(std::string_view name) const;
  // As find(), but throws LookupError (with near names) when unknown.
  const StructType& get(std::string_view name) const;
  // Types whose fingerprint (the first 8 bytes of a message) is `fingerprint`,
  // by full name. Usually one; several when types have the same structure
  // (member names, primitive types, dimensions), which LCM cannot tell apart.
  std::vector<const StructType*> by_fingerprint(int64_t fingerprint) const;

  // All types, by full name.
  const std::vector<const StructType*>& types() const { return sorted_; }

 private:
  void link();
  void check_finite_sizes() const;
  void compute_sizes_and_fingerprints();

  std::vector<std::unique_ptr<StructType>> owned_;  // stable addresses: members point here
  std::vector<const StructType*> sorted_;
  std::map<std::string, const StructType*, std::less<>> by_full_name_;
  std::multimap<std::string, const StructType*, std::less<>> by_short_name_;
  std::multimap<int64_t, const StructType*> by_fingerprint_;
};

}  // namespace hibre::lcmschema
