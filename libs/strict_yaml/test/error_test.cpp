// The one error type of every file format: always printable.
#include <gtest/gtest.h>

#include <string>

#include "strict_yaml/error.hpp"

namespace {

TEST(StrictYamlError, AnErrorQuotingANulByteSaysItAll) {
  const hibre::strict_yaml::Error e({"m.yaml", 3, 9}, std::string("name: 'track\0er' is not valid", 29));
  EXPECT_EQ(std::string(e.what()), "m.yaml:3:9: name: 'track\\x00er' is not valid");
}

}  // namespace
