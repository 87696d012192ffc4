// `recurve reconstruct`: one point file in, its curves out in the chosen format.
#include <iostream>
#include <sstream>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "recurve/metrics.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"
#include "result_formats.hpp"

namespace recurve::cli {

int runReconstruct(int argc, char** argv) {
  Options options;
  std::string format = "edges", input, truthFile;
  bool legend = false;
  Command command{
      "reconstruct",
      {{"--algorithm", [&](const std::string& v) { options.algorithm = v; }},
       {"--format",
        [&](const std::string& v) {
          if (!isResultFormat(v)) throw UsageError("unknown format '" + v + "'");
          format = v;
        }},
       {"--truth", [&](const std::string& v) { truthFile = v; }}},
      [&](const std::string& name, const std::string& text) {
        double v = 0;
        if (!toNumber(text, v))
          throw UsageError("--" + name + " needs a number, got '" + text + "'");
        options.params[name] = v;
      },
      {&input},
      {{"--stages", [&] { options.stages = true; }}, {"--legend", [&] { legend = true; }}}};
  if (!parseArguments(command, argc, argv)) {
    printHelp(std::cout);
    return 0;
  }
  if (input.empty()) throw UsageError("missing INPUT (a file, or - for standard input)");
  if (options.stages && format != "json")
    throw UsageError("--stages needs --format json (the stages are written into the JSON)");
  if (legend && format != "svg")
    throw UsageError("--legend needs --format svg (the legend is drawn in the picture)");
  if (!truthFile.empty() && !legend)
    throw UsageError("--truth needs --format svg --legend (the score is drawn in the legend)");

  const std::string name = input == "-" ? "<stdin>" : input;
  ParsedPoints parsed;
  try {
    parsed = input == "-" ? parsePointsNamed(std::cin, name) : loadPoints(input);
  } catch (const FileError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  checkPointLimit(options.algorithm, parsed.points.size(), name);
  Result result;
  try {
    result = reconstruct(parsed.points, options);
  } catch (const InputError& e) {
    if (e.index() != InputError::kNoIndex)
      std::cerr << name << ":" << parsed.lines[e.index()] << ": ";
    else
      std::cerr << name << ": ";
    std::cerr << e.what() << "\n";
    return 2;
  }
  for (const auto& w : result.warnings) std::cerr << "warning: " << w << "\n";

  SvgLegend svgLegend{options.algorithm, options.params, std::nullopt, legend};
  if (!truthFile.empty()) {
    try {
      const auto truth = loadEdges(truthFile);
      svgLegend.score = evaluateReconstruction(parsed.points, result.edges, truth,
                                               truthOutliers(parsed.points, truth));
    } catch (const FileError& e) {
      std::cerr << e.what() << "\n";
      return 2;
    } catch (const InputError& e) {  // truth that does not fit the points: name the file
      std::cerr << truthFile << ": " << e.what() << "\n";
      return 2;
    }
  }
  std::ostringstream out;
  writeResult(out, format, parsed.points, result, svgLegend);
  emit(out.str());
  return 0;
}

}  // namespace recurve::cli
