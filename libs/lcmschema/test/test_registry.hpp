#pragma once
// The registry the tests use: hibre's lcmtypes plus the test types in lcm/.
#include <string>
#include <vector>

#include "hibre/lcmschema/registry.hpp"

namespace hibre::lcmschema::test {

std::vector<lcmdefs::Source> test_sources();  // lcm/*.lcm, read from the source tree
const Registry& test_registry();              // Registry::hibre(test_sources())
std::string read_file(const std::string& path);
// Registry(sources), callable with a braced list of {file, text}.
inline Registry registry_of(const std::vector<lcmdefs::Source>& sources) { return Registry(sources); }

}  // namespace hibre::lcmschema::test
