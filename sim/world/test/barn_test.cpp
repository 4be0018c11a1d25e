// BARN grids and containment against the data files themselves, read here
// independently of the loader.
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "strict_yaml/error.hpp"
#include "world/barn.hpp"

namespace hibre::world {
namespace {

const std::string kBarn = std::string(HIBRE_WORLDS_DIR) + "/barn";

TEST(WorldBarn, GridsMatchTheFile) {
  const auto grids = load_barn_grids(kBarn + "/barn_grids_300.txt");
  ASSERT_EQ(grids.size(), 300u);
  // Count each world's '1's straight from the text.
  std::ifstream in(kBarn + "/barn_grids_300.txt");
  std::string line;
  int world = -1;
  std::vector<int> ones(300, 0);
  while (std::getline(in, line)) {
    if (line.rfind("# world", 0) == 0) {
      ++world;
      continue;
    }
    for (char c : line) ones[world] += c == '1';
  }
  for (int i = 0; i < 300; ++i) {
    EXPECT_EQ(grids[i].index, i);
    EXPECT_EQ(grids[i].count(), ones[i]) << "world " << i;
    EXPECT_EQ(static_cast<int>(barn_cylinder_centres(grids[i]).size()), ones[i]);
  }
  // Rows 0 and 29 are walls: x = -4.425 and x = -0.075 for every column.
  const auto centres = barn_cylinder_centres(grids[0]);
  int wall = 0;
  for (const auto& c : centres) wall += std::abs(c.x() + 4.425) < 1e-12 || std::abs(c.x() + 0.075) < 1e-12;
  EXPECT_EQ(wall, 60);
  EXPECT_NEAR(centres.front().y(), 5.175, 1e-12);
}

TEST(WorldBarn, ContainmentMatchesMetaJson) {
  std::ifstream in(kBarn + "/barn_meta.json");
  const auto meta = nlohmann::json::parse(in);
  const std::string text = meta.at("containment").get<std::string>();
  // "cylinders r=0.075 at y=0.075 for x in [-4.425,-0.075] (back wall) and at
  //  x=-4.425 and x=-0.075 for y in [0.225,5.025]; ..."
  std::vector<double> numbers;
  const std::regex number(R"(-?\d+\.\d+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
    numbers.push_back(std::stod(it->str()));
  }
  ASSERT_GE(numbers.size(), 8u) << text;
  const double r = numbers[0], back_y = numbers[1], x0 = numbers[2], x1 = numbers[3];
  const double side_a = numbers[4], side_b = numbers[5], y0 = numbers[6], y1 = numbers[7];
  EXPECT_EQ(r, kBarnRadius);
  std::set<std::pair<long, long>> expected;  // in mm, spaced like the grid (0.15 m)
  auto mm = [](double v) { return std::lround(v * 1000); };
  for (double x = x0; x <= x1 + 1e-9; x += 0.15) expected.insert({mm(x), mm(back_y)});
  for (double x : {side_a, side_b}) {
    for (double y = y0; y <= y1 + 1e-9; y += 0.15) expected.insert({mm(x), mm(y)});
  }
  std::set<std::pair<long, long>> got;
  for (const auto& c : barn_containment_centres()) got.insert({mm(c.x()), mm(c.y())});
  EXPECT_EQ(got, expected);
  EXPECT_EQ(barn_containment_centres().size(), expected.size());
}

TEST(WorldBarn, MalformedGridFiles) {
  auto write = [](const std::string& text) {
    const std::string path = ::testing::TempDir() + "/grid.txt";
    std::ofstream(path) << text;
    return path;
  };
  const std::string row(30, '0');
  std::string ok = "# world 0\n";
  for (int i = 0; i < 30; ++i) ok += row + "\n";
  EXPECT_EQ(load_barn_grid(write(ok), 0).count(), 0);
  try {
    load_barn_grid(write("# world 0\n" + row + "\n" + std::string(29, '0') + "\n"), 0);
    FAIL();
  } catch (const strict_yaml::Error& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("30 cells"), std::string::npos);
  }
  std::string bad_char = ok;
  bad_char[12] = 'x';
  try {
    load_barn_grid(write(bad_char), 0);
    FAIL();
  } catch (const strict_yaml::Error& e) {
    EXPECT_EQ(e.where().line, 2);
  }
  EXPECT_THROW(load_barn_grid(write(ok), 5), strict_yaml::Error);
  EXPECT_THROW(load_barn_grid(write("# world 0\n" + row + "\n"), 0), strict_yaml::Error);  // too few rows
}

}  // namespace
}  // namespace hibre::world
