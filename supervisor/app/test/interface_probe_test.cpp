// The interface probe on stand-in programs (sh): what it reads, and how it
// fails on programs that are not hibre modules.
#include "app/interface_probe.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace hibre::supervisor {
namespace {

// `sh -c SCRIPT --interface`: the probe appends --interface, which sh takes as $0.
std::vector<std::string> sh(const std::string& script) { return {"/bin/sh", "-c", script}; }

std::string error_of(const std::vector<std::string>& argv, double timeout_s = 5) {
  try {
    probe_interface(argv, timeout_s);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(InterfaceProbe, ReadsTheJsonThatTheProgramPrints) {
  const auto j = probe_interface(sh(R"(echo '{"module": "x", "services": []}'; echo noise >&2)"));
  EXPECT_EQ(j["module"], "x");
  EXPECT_TRUE(j["services"].is_array());
}

TEST(InterfaceProbe, TheProgramGetsDashDashInterface) {
  const auto j = probe_interface(sh(R"(printf '{"argument": "%s"}' "$0")"));
  EXPECT_EQ(j["argument"], "--interface");
}

TEST(InterfaceProbe, ReadsLongOutput) {
  // More than a pipe's buffer (64 kB), so the probe must read while it runs.
  const auto j = probe_interface(
      sh(R"(printf '{"doc": "'; i=0; while [ $i -lt 20000 ]; do printf 'xxxxxxxx'; i=$((i+1)); done; printf '"}')"));
  EXPECT_EQ(j["doc"].get<std::string>().size(), 160000u);
}

TEST(InterfaceProbe, FailuresSayWhat) {
  EXPECT_NE(error_of(sh("exit 3")).find("exited with code 3"), std::string::npos);
  EXPECT_NE(error_of(sh("echo not json")).find("did not print an interface"), std::string::npos);
  EXPECT_NE(error_of(sh("echo '[1, 2]'")).find("did not print an interface"), std::string::npos);
  EXPECT_NE(error_of({"/nonexistent/hibre-thing"}).find("cannot run /nonexistent/hibre-thing: No such file"),
            std::string::npos);
  EXPECT_NE(error_of(sh("kill -9 $$")).find("killed by signal 9"), std::string::npos);
  EXPECT_NE(error_of({}).find("no command"), std::string::npos);
}

TEST(InterfaceProbe, ACommandLineTooLongIsReportedAsSuch) {
  // One argument over the kernel's limit per argument (MAX_ARG_STRLEN):
  // exec fails with E2BIG, which is no fault of the program.
  std::vector<std::string> argv = {"/bin/true", "--params", std::string(200000, 'x')};
  const std::string e = error_of(argv);
  EXPECT_NE(e.find("Argument list too long: its command line is too long"), std::string::npos) << e;
  EXPECT_EQ(e.find("exited with code 127"), std::string::npos) << e;
}

TEST(InterfaceProbe, AProgramThatDoesNotEndIsKilledAtTheTimeout) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of(sh("exec sleep 30"), 0.3);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(e.find("no answer within"), std::string::npos) << e;
  EXPECT_LT(s, 5.0) << "killed, not waited for";
  EXPECT_GE(s, 0.29);
}

}  // namespace
}  // namespace hibre::supervisor
