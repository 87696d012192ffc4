// How `recurve reconstruct` writes a result: edges, polylines, json or svg.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "recurve/svg.hpp"
#include "recurve/types.hpp"

namespace recurve::cli {

// True for the names --format takes.
bool isResultFormat(const std::string& format);

// `result` of `points` in `format`, one of the above; svg carries `legend` (the library's
// one SVG writer, svg.hpp).
void writeResult(std::ostream& out, const std::string& format, const std::vector<Point>& points,
                 const Result& result, const SvgLegend& legend);

}  // namespace recurve::cli
