// embind: the curves as SVG, by the library's one writer (svg.hpp), for the app's export.
#include "recurve/svg.hpp"

#include "convert.hpp"

namespace recurve::wasm {
namespace {

// `xy` with the polylines packed as a result carries them (polylineOffsets, polylineIndices,
// polylineClosed), and null or {algorithm, params, score (a Score or null), visible}.
val curvesSvgJs(const val& xy, const val& offsets, const val& indices, const val& closed,
                const val& legend) {
  return guarded([&] {
    const std::vector<Point> points = pointsFromJs(xy);
    const std::vector<std::uint32_t> starts = idsFromJs(offsets), flat = idsFromJs(indices),
                                     flags = idsFromJs(closed);
    std::vector<Polyline> polylines(flags.size());
    for (std::size_t k = 0; k < polylines.size(); ++k) {
      if (k + 1 >= starts.size() || starts[k] > starts[k + 1] || starts[k + 1] > flat.size())
        throw InputError("polyline " + std::to_string(k) + ": offsets out of order or range");
      polylines[k].indices.assign(flat.begin() + starts[k], flat.begin() + starts[k + 1]);
      polylines[k].closed = flags[k] != 0;
    }
    SvgLegend shown;
    if (!legend.isNull()) {
      Options options = optionsFromJs(legend["algorithm"].as<std::string>(), legend["params"]);
      shown.algorithm = std::move(options.algorithm);
      shown.params = std::move(options.params);
      shown.visible = legend["visible"].as<bool>();
      const val score = legend["score"];
      if (!score.isNull()) {
        Metrics& m = shown.score.emplace();
        m.exact = score["exact"].as<bool>();
        m.f1 = score["f1"].as<double>();
        m.hausdorff = score["hausdorff"].as<double>();
        m.topologyCorrect = score["topologyCorrect"].as<bool>();
      }
    }
    return val(curvesSvg(points, polylines, legend.isNull() ? nullptr : &shown));
  });
}

}  // namespace
}  // namespace recurve::wasm

EMSCRIPTEN_BINDINGS(recurve_svg) { emscripten::function("curvesSvg", &recurve::wasm::curvesSvgJs); }
