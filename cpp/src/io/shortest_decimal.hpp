// Numbers as the shortest decimal text that reads back as the same double, for the files
// the core writes (dataset files, SVG).
#pragma once

#include <string>

namespace recurve {

// The fewest significant digits, 1 to 17, with which printf's %g of `value` (finite) reads
// back exactly through strtod.
int shortestPrecision(double value);

// Appends `value` as %g with shortestPrecision digits.
void appendShortestDecimal(std::string& out, double value);
std::string shortestDecimal(double value);

}  // namespace recurve
