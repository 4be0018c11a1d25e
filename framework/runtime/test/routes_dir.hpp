#pragma once
// A test's LCM route tables in a folder of its own ($HIBRE_LCM_ROUTES_DIR),
// so that tests never see each other's tables nor a real run's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace hibre::rt {

class RoutesDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("hibre-routes-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    ::setenv("HIBRE_LCM_ROUTES_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("HIBRE_LCM_ROUTES_DIR");
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
};

}  // namespace hibre::rt
