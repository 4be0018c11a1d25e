// Bounded loading: hostile documents are refused by size, not by time.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "strict_yaml/load.hpp"

namespace {

using hibre::strict_yaml::Error;
using hibre::strict_yaml::Limits;
using hibre::strict_yaml::load_file;
using hibre::strict_yaml::load_text;

// Ten levels of ten aliases each: 10^10 nodes once expanded.
std::string laughs(int levels) {
  std::string s = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < levels; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    s += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 10; ++k) s += ", " + p;
    s += "]\n";
  }
  return s;
}

std::string error_of(const std::string& text, const Limits& limits = {}) {
  try {
    load_text(text, "f.yaml", limits);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(StrictYamlLoad, ReadsAnOrdinaryDocument) {
  const YAML::Node n = load_text("a: 1\nb: [x, &y 2, *y]\n", "f.yaml");
  EXPECT_EQ(n["b"][2].as<int>(), 2);
}

TEST(StrictYamlLoad, RefusesABillionLaughsAtTheAliasThatOverflows) {
  const std::string e = error_of(laughs(10));
  // a4 (line 5) is the first to hold more than 100000 nodes.
  EXPECT_EQ(e.rfind("f.yaml:5:1: a4[", 0), 0u) << e;
  EXPECT_NE(e.find("expands to more than 100000 nodes"), std::string::npos) << e;
}

TEST(StrictYamlLoad, CountsEveryUseOfAnAlias) {
  Limits l;
  l.max_nodes = 1000;
  EXPECT_EQ(error_of(laughs(2), l), "");  // ~120 nodes
  EXPECT_NE(error_of(laughs(4), l).find("more than 1000 nodes"), std::string::npos);
}

TEST(StrictYamlLoad, BoundsTheExpandedText) {
  Limits l;
  l.max_scalar_bytes = 1000;
  const std::string big(200, 'x');
  const std::string text = "a: &a " + big + "\nb: [*a, *a, *a, *a, *a, *a]\n";
  EXPECT_NE(error_of(text, l).find("text expands to more than 1000 bytes"), std::string::npos);
}

TEST(StrictYamlLoad, BoundsTheDepth) {
  std::string deep(100, '[');
  deep += std::string(100, ']');
  EXPECT_NE(error_of(deep).find("nests deeper than 64 levels"), std::string::npos);
}

TEST(StrictYamlLoad, SyntaxErrorsHaveLineAndColumn) {
  EXPECT_EQ(error_of("a: 1\nb: [\n").rfind("f.yaml:", 0), 0u);
  EXPECT_NE(error_of("a: 1\nb: [\n").find("YAML syntax error"), std::string::npos);
}

TEST(StrictYamlLoad, RefusesAHugeFileBeforeReadingIt) {
  const std::string path = testing::TempDir() + "strict_yaml_huge.yaml";
  {
    std::ofstream out(path);
    out << "a: " << std::string(2000, 'x') << "\n";
  }
  Limits l;
  l.max_bytes = 1000;
  try {
    load_file(path, l);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": is larger than 1000 bytes");
  }
  std::remove(path.c_str());
}

TEST(StrictYamlLoad, AMissingFileIsAnError) {
  EXPECT_THROW(load_file("/nonexistent/f.yaml"), Error);
}

}  // namespace
