// module_main's command line: --log-level is checked, --interface prints the
// spec (stdout) and exits.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <hibre/example_state_t.hpp>

#include "runtime/module_main.hpp"

namespace hibre::rt {
namespace {

int run(std::vector<std::string> args) {
  ModuleSpec spec("probe", "a module for its command line");
  spec.poster<hibre::example_state_t>("state", "a poster");
  args.insert(args.begin(), "hibre-probe");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return module_main(spec, static_cast<int>(argv.size()), argv.data());
}

TEST(ModuleMain, LogLevelIsCheckedAndInterfacePrintsTheSpec) {
  EXPECT_NE(run({"--log-level", "loud", "--interface"}), 0);
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(run({"--log-level", "debug", "--interface"}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("\"module\": \"probe\""), std::string::npos) << out;
  EXPECT_NE(out.find("HIBRE/probe/state"), std::string::npos) << out;
}

TEST(ModuleMain, ABadParameterIsAnErrorNotACrash) {
  EXPECT_EQ(run({"--lcm-url", "memq://", "--param", "nope=1"}), 2);
}

}  // namespace
}  // namespace hibre::rt
