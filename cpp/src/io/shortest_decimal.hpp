// Numbers as the shortest decimal text that reads back as the same double, for the files
// the core writes (dataset files, SVG).
#pragma once

#include <string>

namespace recurve {

// Appends `value` (finite) as printf's %g with the fewest significant digits, 1 to 17,
// that strtod reads back exactly.
void appendShortestDecimal(std::string& out, double value);
std::string shortestDecimal(double value);

}  // namespace recurve
