#include "io/shortest_decimal.hpp"

#include <cstdio>
#include <cstdlib>

namespace recurve {
namespace {

struct Digits {
  char text[32];
  int length;
};

Digits withPrecision(double value, int precision) {
  Digits d{};
  d.length = std::snprintf(d.text, sizeof d.text, "%.*g", precision, value);
  return d;
}

bool readsBack(const Digits& d, double value) { return std::strtod(d.text, nullptr) == value; }

}  // namespace

void appendShortestDecimal(std::string& out, double value) {
  // A precision that reads back makes every larger one read back too (the nearest decimal
  // with more digits is no farther), so the fewest digits can be searched for by halves.
  // Coordinates mostly need 15 to 17 digits: try 15 first.
  Digits best = withPrecision(value, 15);
  if (readsBack(best, value)) {
    int low = 1, high = 15;  // `high` reads back; the answer is in [low, high]
    while (low < high) {
      const int middle = (low + high) / 2;
      const Digits d = withPrecision(value, middle);
      if (readsBack(d, value)) {
        high = middle;
        best = d;
      } else {
        low = middle + 1;
      }
    }
  } else {
    best = withPrecision(value, 16);
    if (!readsBack(best, value)) best = withPrecision(value, 17);
  }
  out.append(best.text, static_cast<std::size_t>(best.length));
}

std::string shortestDecimal(double value) {
  std::string out;
  appendShortestDecimal(out, value);
  return out;
}

}  // namespace recurve
