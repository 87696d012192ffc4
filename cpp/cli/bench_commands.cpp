// `recurve bench` and `recurve bench-edits`: timings as one JSON object per line.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "io/json.hpp"
#include "recurve/benchmark.hpp"
#include "recurve/reconstruct.hpp"

namespace recurve::cli {

namespace {

// The algorithm both benchmarks time by default: the registry's first incremental one,
// whose Session edits are worth timing.
std::string defaultBenchAlgorithm() {
  for (const AlgorithmInfo& a : algorithms())
    if (a.incremental) return a.id;
  return algorithms().front().id;
}

// Options shared by `bench` and `bench-edits`; `edits` is only accepted by the latter.
struct BenchOptions {
  std::vector<std::size_t> sizes;
  std::vector<std::string> ids{defaultBenchAlgorithm()};
  int repeats = 3;
  int edits = 1000;
  std::string shape = "curve";
};

// Nullopt when --help was asked for.
std::optional<BenchOptions> parseBenchOptions(int argc, char** argv, const std::string& name,
                                              std::vector<std::size_t> sizes, bool acceptsEdits) {
  BenchOptions o;
  o.sizes = std::move(sizes);
  Command command{
      name,
      {{"--sizes",
        [&](const std::string& v) {
          o.sizes.clear();
          for (const std::string& item : splitList(v))
            o.sizes.push_back(parseCount("--sizes", item));
        }},
       {"--algorithms", [&](const std::string& v) { o.ids = splitList(v); }},
       {"--repeats", [&](const std::string& v) { o.repeats = parsePositive("--repeats", v); }}},
      nullptr,
      {}};
  if (acceptsEdits)
    command.options.emplace_back(
        "--edits", [&](const std::string& v) { o.edits = parsePositive("--edits", v); });
  else
    command.options.emplace_back("--shape", [&](const std::string& v) { o.shape = v; });
  if (!parseArguments(command, argc, argv)) return std::nullopt;
  return o;
}

void writeEditTimes(std::ostream& out, const EditTimes& t) {
  json::ObjectWriter(out)
      .field("median", t.median)
      .field("p99", t.p99)
      .field("max", t.max)
      .field("samples", t.samples)
      .close();
}

}  // namespace

int runBench(int argc, char** argv) {
  const auto o = parseBenchOptions(argc, argv, "bench", {1000, 10000, 100000, 1000000}, false);
  if (!o) {
    printHelp(std::cout);
    return 0;
  }
  for (const std::size_t n : o->sizes) {
    const auto points = benchmarkPoints(o->shape, n);
    for (const auto& id : o->ids) {
      Options options;
      options.algorithm = id;
      const auto t = benchmarkAlgorithm(points, options, n >= 1000000 ? 1 : o->repeats);
      json::ObjectWriter(std::cout)
          .field("n", n)
          .field("shape", o->shape)
          .field("algorithm", id)
          .field("delaunayMilliseconds", t.delaunayMilliseconds)
          .field("reconstructMilliseconds", t.reconstructMilliseconds)
          .field("edges", t.edges)
          .close();
      std::cout << std::endl;
      checkStdout();
    }
  }
  return 0;
}

int runBenchEdits(int argc, char** argv) {
  const auto o = parseBenchOptions(argc, argv, "bench-edits", {10000, 100000, 1000000}, true);
  if (!o) {
    printHelp(std::cout);
    return 0;
  }
  for (const std::size_t n : o->sizes) {
    const auto points = benchmarkCurve(n);
    for (const auto& id : o->ids) {
      Options options;
      options.algorithm = id;
      const auto t = benchmarkEdits(points, options, o->edits, n >= 1000000 ? 1 : o->repeats);
      json::ObjectWriter line(std::cout);
      line.field("n", n)
          .field("algorithm", id)
          .field("incremental", t.incremental)
          .field("loadMilliseconds", t.loadMilliseconds)
          .field("reconstructMilliseconds", t.reconstructMilliseconds);
      writeEditTimes(line.key("move"), t.move);
      writeEditTimes(line.key("insert"), t.insert);
      writeEditTimes(line.key("remove"), t.remove);
      line.close();
      std::cout << std::endl;
      checkStdout();
    }
  }
  return 0;
}

}  // namespace recurve::cli
