// The run's folder: locked for the run, never reused silently, and --force
// empties only a folder that holds a run.
#include "app/run_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hibre::supervisor {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::path(testing::TempDir()) /
                  ("run_folder_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
  void touch(const std::string& name) const { std::ofstream(path / name) << "x\n"; }
};

std::string error_of(const fs::path& dir, bool force) {
  try {
    RunFolder f(dir.string(), force);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolder, CreatesAMissingFolder) {
  TempDir t;
  RunFolder f((t.path / "a" / "b").string(), false);
  EXPECT_TRUE(fs::is_directory(t.path / "a" / "b"));
}

TEST(RunFolder, AFolderInUseIsRefusedEvenWithForce) {
  TempDir t;
  RunFolder first(t.path.string(), false);
  EXPECT_NE(error_of(t.path, false).find("is in use by another run"), std::string::npos);
  EXPECT_NE(error_of(t.path, true).find("is in use by another run"), std::string::npos);
}

TEST(RunFolder, TheLockGoesWithTheRun) {
  TempDir t;
  { RunFolder first(t.path.string(), false); }
  EXPECT_EQ(error_of(t.path, false), "");
}

TEST(RunFolder, AFolderWithAnEarlierRunIsRefusedUnlessForced) {
  TempDir t;
  fs::create_directories(t.path / "sub");
  t.touch("summary.json");
  t.touch("run.lcmlog");
  const std::string e = error_of(t.path, false);
  EXPECT_NE(e.find("already holds files"), std::string::npos) << e;
  EXPECT_NE(e.find("--force"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(t.path / "summary.json"));
  RunFolder f(t.path.string(), true);
  EXPECT_TRUE(fs::is_empty(t.path));
}

TEST(RunFolder, ForceNeverEmptiesAFolderThatIsNotARun) {
  TempDir t;
  fs::create_directories(t.path);
  t.touch("thesis.tex");
  EXPECT_NE(error_of(t.path, true).find("not emptied"), std::string::npos);
  EXPECT_TRUE(fs::exists(t.path / "thesis.tex"));
}

}  // namespace
}  // namespace hibre::supervisor
