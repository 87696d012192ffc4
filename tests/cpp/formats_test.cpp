// The shared point-file fixtures (tests/data/formats, described in its expected.json)
// read by the CLI's parser: the same points bit for bit, or a ParseError on the same line
// the app refuses. tests/web/io/formats_parity.test.ts runs the app's parser and the CLI on
// the same files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include "recurve/point_io.hpp"

namespace {

TEST(Formats, SharedFixturesReadAsTheAppReadsThem) {
  namespace pt = boost::property_tree;
  const std::string dir = RECURVE_FORMAT_DATA;
  pt::ptree manifest;
  pt::read_json(dir + "/expected.json", manifest);
  std::size_t checked = 0;
  for (const auto& [file, expected] : manifest.get_child("cases")) {
    SCOPED_TRACE(file);
    std::ifstream in(dir + "/" + file, std::ios::binary);
    ASSERT_TRUE(in);
    ++checked;
    if (const auto points = expected.get_child_optional("points")) {
      const recurve::ParsedPoints parsed = recurve::parsePoints(in);
      ASSERT_EQ(parsed.points.size(), points->size());
      std::size_t k = 0;
      for (const auto& [unused, xy] : *points) {
        (void)unused;
        const double x = std::strtod(xy.front().second.data().c_str(), nullptr);
        const double y = std::strtod(xy.back().second.data().c_str(), nullptr);
        EXPECT_EQ(parsed.points[k].x, x) << k;
        EXPECT_EQ(parsed.points[k].y, y) << k;
        ++k;
      }
      continue;
    }
    const std::string error = expected.get<std::string>("error");
    try {
      // Non-finite values are read here and refused by validation, naming their line.
      const recurve::ParsedPoints parsed = recurve::parsePoints(in);
      std::size_t k = 0;
      while (k < parsed.points.size() && std::isfinite(parsed.points[k].x) &&
             std::isfinite(parsed.points[k].y))
        ++k;
      ASSERT_LT(k, parsed.points.size()) << "read " << parsed.points.size() << " points";
      EXPECT_EQ(std::to_string(parsed.lines[k]), error);
    } catch (const recurve::ParseError& e) {
      if (error != "file") {
        EXPECT_EQ(std::to_string(e.line()), error) << e.what();
      }
    }
  }
  EXPECT_GE(checked, 10u);
}

}  // namespace
