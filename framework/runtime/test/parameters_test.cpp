#include <gtest/gtest.h>

#include "runtime/parameters.hpp"

namespace hibre::rt {
namespace {

TEST(Parameters, TypesAndValidatorsAreChecked) {
  Parameters p;
  p.declare({"gain", ParamType::Number, 1.0, "a gain", validators::in_range(0, 10)});
  p.declare({"mode", ParamType::String, "svd", "solve", validators::one_of({"svd", "pinv"})});
  p.declare({"n", ParamType::Integer, 3, "count", {}});
  p.declare({"on", ParamType::Boolean, true, "switch", {}});
  EXPECT_FALSE(p.set("gain", 2));  // an integer is a number
  EXPECT_DOUBLE_EQ(p.number("gain"), 2.0);
  EXPECT_TRUE(p.set("gain", 11));
  EXPECT_TRUE(p.set("gain", "x"));
  EXPECT_DOUBLE_EQ(p.number("gain"), 2.0);  // unchanged by refused values
  EXPECT_TRUE(p.set("mode", "qr"));
  EXPECT_FALSE(p.set("mode", "pinv"));
  EXPECT_TRUE(p.set("n", 2.5));
  EXPECT_TRUE(p.set("on", 1));
  EXPECT_TRUE(p.set("missing", 1));
  auto err = p.set("gain", -1);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("gain"), std::string::npos);
  EXPECT_EQ(p.values()["mode"], "pinv");
}

}  // namespace
}  // namespace hibre::rt
