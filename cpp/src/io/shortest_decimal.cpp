#include "io/shortest_decimal.hpp"

#include <cstdio>
#include <cstdlib>

namespace recurve {
namespace {

bool readsBack(double value, int precision) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", precision, value);
  return std::strtod(text, nullptr) == value;
}

}  // namespace

int shortestPrecision(double value) {
  // A precision that reads back makes every larger one read back too (the nearest decimal
  // with more digits is no farther), so the fewest digits can be searched for by halves.
  // Coordinates mostly need 15 to 17 digits: try 15 first.
  if (!readsBack(value, 15)) return readsBack(value, 16) ? 16 : 17;
  int low = 1, high = 15;  // `high` reads back; the answer is in [low, high]
  while (low < high) {
    const int middle = (low + high) / 2;
    if (readsBack(value, middle))
      high = middle;
    else
      low = middle + 1;
  }
  return high;
}

void appendShortestDecimal(std::string& out, double value) {
  char text[32];
  const int length = std::snprintf(text, sizeof text, "%.*g", shortestPrecision(value), value);
  out.append(text, static_cast<std::size_t>(length));
}

std::string shortestDecimal(double value) {
  std::string out;
  appendShortestDecimal(out, value);
  return out;
}

}  // namespace recurve
