// The edges of what the core accepts, each side of the line: coordinates at exactly
// ±1e150 (the documented limit) and just past it, in reconstruct() and in a Session's
// inserts and moves, for x and y alike; and a file that starts with a UTF-8 byte order
// mark, as editors on Windows write them; and exactly the documented point count.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/validation.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"
#include "recurve/session.hpp"

namespace recurve {
namespace {

constexpr double kLimit = 1e150;
const double kPast = std::nextafter(kLimit, std::numeric_limits<double>::infinity());

Options cncur() {
  Options o;
  o.algorithm = "cncur";
  return o;
}

// The index InputError names for `points`, or -1 when they are accepted.
long refusedAt(const std::vector<Point>& points) {
  try {
    reconstruct(points, cncur());
  } catch (const InputError& e) {
    return static_cast<long>(e.index());
  }
  return -1;
}

TEST(CoordinateLimit, ExactlyTheLimitIsAcceptedOnBothAxesAndBothSides) {
  const std::vector<Point> corners = {{kLimit, kLimit}, {-kLimit, kLimit}, {-kLimit, -kLimit}};
  EXPECT_EQ(refusedAt(corners), -1);
  const Result r = reconstruct(corners, cncur());
  EXPECT_EQ(r.edges.size(), 3u);
}

TEST(CoordinateLimit, JustPastTheLimitIsRefusedNamingThePointOnEitherAxis) {
  EXPECT_EQ(refusedAt({{0, 0}, {1, 0}, {kPast, 1}}), 2);
  EXPECT_EQ(refusedAt({{0, 0}, {1, 0}, {1, -kPast}}), 2);
  EXPECT_EQ(refusedAt({{0, 0}, {-kPast, 0}, {1, 1}}), 1);
  EXPECT_EQ(refusedAt({{0, kPast}, {1, 0}, {1, 1}}), 0);
}

TEST(CoordinateLimit, ASessionAcceptsTheLimitAndRefusesMovesPastItOnEitherAxis) {
  Session s(cncur());
  EXPECT_THROW(s.insert({{0, 0}, {0, -kPast}}), InputError);
  EXPECT_TRUE(s.ids().empty());
  s.insert({{0, 0}, {1, 0}, {0, kLimit}});
  for (const Point to : {Point{kPast, 0}, Point{-kPast, 0}, Point{0, kPast}, Point{0, -kPast},
                         Point{0, std::nan("")}}) {
    SCOPED_TRACE(std::to_string(to.x) + ", " + std::to_string(to.y));
    EXPECT_THROW(s.move(1, to), InputError);
    EXPECT_EQ(s.point(1).x, 1);
    EXPECT_EQ(s.point(1).y, 0);
  }
  s.move(1, {-kLimit, -kLimit});
  EXPECT_EQ(s.point(1).y, -kLimit);
}

TEST(PointLimit, ExactlyTheLimitIsAcceptedAndOneMoreRefused) {
  // Checked before any work is done, so a drawing of exactly the documented limit passes
  // the check (validatePoints is what reconstruct() and every entry point call first).
  std::vector<Point> points(kMaxPoints, Point{0, 0});
  EXPECT_NO_THROW(validatePoints(points));
  points.push_back({0, 0});
  try {
    validatePoints(points);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too many points: 4000001"), std::string::npos)
        << e.what();
  }
}

ParsedPoints parse(const std::string& text) {
  std::istringstream in(text);
  return parsePoints(in);
}

TEST(PointFiles, AByteOrderMarkBeforeTheFirstLineIsSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  const auto plain = parse(bom + "0 0\n1 0\n0 1\n");
  ASSERT_EQ(plain.points.size(), 3u);
  EXPECT_EQ(plain.points[0].x, 0);
  EXPECT_EQ(plain.lines, (std::vector<std::size_t>{1, 2, 3}));
  // Before a comment, and on a file with Windows line ends.
  EXPECT_EQ(parse(bom + "# drawn by hand\r\n2,3\r\n4,5\r\n").points.size(), 2u);
}

}  // namespace
}  // namespace recurve
