// recurve: the native command-line tool. Parses arguments and formats output only; all
// reconstruction logic lives in the core library.
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "arguments.hpp"
#include "io/json.hpp"
#include "recurve/benchmark.hpp"
#include "recurve/dataset.hpp"
#include "recurve/evaluation.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"

namespace {

using namespace recurve;
using cli::Command;
using cli::UsageError;

// OTR's cost grows with about the square of the point count (a 45 x 45 grid takes 9 s, a
// 100 x 100 one 145 s, with no progress to show), so the CLI refuses it past this.
constexpr std::size_t kOtrMaxPoints = 5000;

// Throws Error when `algorithm` is otr and `points` is past kOtrMaxPoints; `what` names
// the input.
void checkOtrSize(const std::string& algorithm, std::size_t points, const std::string& what) {
  if (algorithm != "otr" || points <= kOtrMaxPoints) return;
  throw Error(what + ": " + std::to_string(points) + " points, more than the " +
              std::to_string(kOtrMaxPoints) +
              " otr takes on the command line (it would run for minutes); use auto, sigdt or "
              "crust");
}

// Flushes standard output and throws WriteError when anything written to it failed (a
// full disk, /dev/full): the exit status must not claim success.
void checkStdout() {
  if (std::cout) {
    errno = 0;
    std::cout.flush();
  }
  if (!std::cout)
    throw WriteError(std::string("write error: standard output: ") +
                     (errno ? std::strerror(errno) : "input/output error"));
}

// Writes a command's whole output and checks it at once, while errno still says why.
void emit(const std::string& text) {
  errno = 0;
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  checkStdout();
}

void printHelp(std::ostream& out) {
  out << "Usage:\n"
         "  recurve reconstruct [--algorithm ID] [--delta D] [--PARAM VALUE ...]\n"
         "                      [--format edges|polylines|json|svg] [--stages] INPUT|-\n"
         "                          ID defaults to auto, which needs no parameters; --stages\n"
         "                          (with --format json) adds the algorithm's named stages\n"
         "  recurve algorithms      list algorithms: id, name, description and whether a live\n"
         "                          session updates in place (incremental) or recomputes (global)\n"
         "  recurve bench [--sizes N,N,...] [--algorithms a,b,...] [--repeats R]\n"
         "                [--shape curve|curve-outliers|collinear|grid]\n"
         "                          time reconstruct() and the Delaunay triangulation alone on\n"
         "                          points along a closed curve; one JSON object per line\n"
         "  recurve bench-edits [--sizes N,N,...] [--algorithms a,b,...] [--edits E]\n"
         "                      [--repeats R]\n"
         "                          time Session edits on the same points: median, 99th\n"
         "                          percentile and max ms per move, single-point insert and\n"
         "                          remove (each with its changes()), against reconstruct()\n"
         "                          from scratch; one JSON object per line\n"
         "  recurve dataset OUTDIR [--seed S] [--force]\n"
         "                          write the ground-truth benchmark: NAME.xy, NAME.gt (`i j`\n"
         "                          per line, 0-based) and index.json (class, noise, sampling);\n"
         "                          an OUTDIR that is not empty needs --force to be written over;\n"
         "                          a run into the same OUTDIR at the same time fails, not mixes\n"
         "  recurve eval DATASET_DIR [--algorithms a,b,...] [--format markdown|csv|json]\n"
         "                          run every algorithm on every case of a dataset; per\n"
         "                          algorithm and feature class: percent exact, percent with\n"
         "                          the truth's topology (pieces and cycles), mean F1,\n"
         "                          Hausdorff and RMS distance (fraction of the bounding-box\n"
         "                          diagonal) and time. An algorithm may carry parameters,\n"
         "                          ID:NAME=VALUE[:NAME=VALUE...] (e.g. cncur:delta=1.8),\n"
         "                          reported as `ID (NAME=VALUE; ...)`; without, defaults\n"
         "  recurve eval --truth FILE.gt [--algorithm A] [--format ...] POINTS.xy\n"
         "                          the same metrics for one point set\n"
         "  recurve --help\n\n"
         "INPUT is text, one point per line: `x y`, separated by whitespace or a comma.\n"
         "Blank lines and lines starting with '#' are skipped. '-' reads standard input.\n"
         "A line may hold 4096 bytes, an input 256 MiB and 4,000,000 points; control bytes in\n"
         "a point line are refused. Numbers are decimal (no hexadecimal). The text is UTF-8,\n"
         "or UTF-16 with its byte order mark; LF, CRLF and CR end lines. otr takes at most\n"
         "5000 points here; eval without --algorithms skips it on larger cases, with a note.\n\n"
         "Formats:\n"
         "  edges      `i j` per line: 0-based indices of the points in input order, i<j, sorted\n"
         "             (default)\n"
         "  polylines  one chain per line: `closed|open i j k ...`\n"
         "  json       {\"edges\": [[i,j],...], \"polylines\": [...], \"stats\": {...}}; with\n"
         "             --stages also \"stages\": [{\"id\", \"caption\", \"edges\", \"circles\":\n"
         "             [[x,y,r],...], \"points\": [[x,y],...]}, ...], the last one's edges the "
         "result's\n"
         "  svg        the points and the curves as an SVG drawing\n\n"
         "Bad input is reported as `file:line: message` on standard error, exit code 2, and so\n"
         "is an option given twice. A failed write is `write error: ...`, exit code 1.\n\n"
         "Algorithms:\n";
  for (const auto& a : algorithms()) {
    out << "  " << std::left << std::setw(14) << a.id << a.description << "\n";
    for (const auto& p : a.params) {
      out << "    --" << std::setw(10) << p.name << p.description << " [" << p.min << ", " << p.max
          << "]";
      if (!p.optional) out << ", default " << p.defaultValue;
      out << "\n";
    }
  }
}

void writeJson(std::ostream& out, const Result& r) {
  json::ObjectWriter result(out);
  result.key("edges") << "[";
  for (std::size_t i = 0; i < r.edges.size(); ++i) {
    out << (i ? "," : "") << "[" << r.edges[i].first << "," << r.edges[i].second << "]";
  }
  out << "]";
  result.key("polylines") << "[";
  for (std::size_t i = 0; i < r.polylines.size(); ++i) {
    out << (i ? "," : "");
    json::ObjectWriter line(out);
    line.field("closed", r.polylines[i].closed);
    line.key("indices") << "[";
    for (std::size_t k = 0; k < r.polylines[i].indices.size(); ++k) {
      out << (k ? "," : "") << r.polylines[i].indices[k];
    }
    out << "]";
    line.close();
  }
  out << "]";
  // The points left out as stray, by index (always present, so readers need no default).
  result.key("outliers") << "[";
  for (std::size_t i = 0; i < r.outliers.size(); ++i) out << (i ? "," : "") << r.outliers[i];
  out << "]";
  json::ObjectWriter stats(result.key("stats"));
  stats.field("points", r.stats.points)
      .field("duplicatesMerged", r.stats.duplicatesMerged)
      .field("edges", r.stats.edges)
      .field("curves", r.stats.curves)
      .field("milliseconds", r.stats.milliseconds)
      .close();
  if (!r.proxyPoints.empty()) {
    // The denoised proxy: its own points, and edges over their indices.
    json::ObjectWriter proxy(result.key("proxy"));
    proxy.key("points") << "[" << std::setprecision(17);
    for (std::size_t i = 0; i < r.proxyPoints.size(); ++i)
      out << (i ? "," : "") << "[" << r.proxyPoints[i].x << "," << r.proxyPoints[i].y << "]";
    out << "]";
    proxy.key("edges") << "[";
    for (std::size_t i = 0; i < r.proxyEdges.size(); ++i)
      out << (i ? "," : "") << "[" << r.proxyEdges[i].first << "," << r.proxyEdges[i].second << "]";
    out << "]";
    proxy.close();
  }
  if (!r.stages.empty()) {
    result.key("stages") << "[" << std::setprecision(17);
    for (std::size_t s = 0; s < r.stages.size(); ++s) {
      const Stage& stage = r.stages[s];
      out << (s ? "," : "");
      json::ObjectWriter item(out);
      item.field("id", stage.id).field("caption", stage.caption);
      item.key("edges") << "[";
      for (std::size_t i = 0; i < stage.edges.size(); ++i)
        out << (i ? "," : "") << "[" << stage.edges[i].first << "," << stage.edges[i].second << "]";
      out << "]";
      item.key("circles") << "[";
      for (std::size_t i = 0; i < stage.circles.size(); ++i) {
        const Circle& c = stage.circles[i];
        out << (i ? "," : "") << "[" << c.centre.x << "," << c.centre.y << "," << c.radius << "]";
      }
      out << "]";
      item.key("points") << "[";
      for (std::size_t i = 0; i < stage.points.size(); ++i)
        out << (i ? "," : "") << "[" << stage.points[i].x << "," << stage.points[i].y << "]";
      out << "]";
      item.close();
    }
    out << "]";
  }
  result.key("warnings") << "[";
  for (std::size_t i = 0; i < r.warnings.size(); ++i) {
    out << (i ? "," : "");
    json::writeString(out, r.warnings[i]);
  }
  out << "]";
  result.close();
  out << "\n";
}

void writeSvg(std::ostream& out, const std::vector<Point>& pts, const Result& r) {
  double minX = std::numeric_limits<double>::infinity(), minY = minX, maxX = -minX, maxY = -minX;
  for (const auto& p : pts) {
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  }
  if (pts.empty()) minX = minY = 0, maxX = maxY = 1;
  const double size = std::max({maxX - minX, maxY - minY, 1e-300});
  const double scale = 1000 / size, pad = 20;
  auto X = [&](double x) { return pad + (x - minX) * scale; };
  auto Y = [&](double y) { return pad + (maxY - y) * scale; };  // y up, as in the data
  out << std::setprecision(10) << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 "
      << (maxX - minX) * scale + 2 * pad << " " << (maxY - minY) * scale + 2 * pad << "\">\n";
  for (const auto& line : r.polylines) {
    out << "<" << (line.closed ? "polygon" : "polyline") << " fill=\"none\" stroke=\""
        << (line.closed ? "#1565c0" : "#c62828") << "\" stroke-width=\"2\" points=\"";
    for (auto i : line.indices) out << X(pts[i].x) << "," << Y(pts[i].y) << " ";
    out << "\"/>\n";
  }
  for (const auto& p : pts)
    out << "<circle cx=\"" << X(p.x) << "\" cy=\"" << Y(p.y) << "\" r=\"2.5\"/>\n";
  out << "</svg>\n";
}

int runReconstruct(int argc, char** argv) {
  Options options;
  std::string format = "edges", input;
  Command command{"reconstruct",
                  {{"--algorithm", [&](const std::string& v) { options.algorithm = v; }},
                   {"--format",
                    [&](const std::string& v) {
                      if (v != "edges" && v != "polylines" && v != "json" && v != "svg")
                        throw UsageError("unknown format '" + v + "'");
                      format = v;
                    }}},
                  [&](const std::string& name, const std::string& text) {
                    double v = 0;
                    if (!cli::toNumber(text, v))
                      throw UsageError("--" + name + " needs a number, got '" + text + "'");
                    options.params[name] = v;
                  },
                  {&input},
                  {{"--stages", [&] { options.stages = true; }}}};
  if (!cli::parseArguments(command, argc, argv)) {
    printHelp(std::cout);
    return 0;
  }
  if (input.empty()) throw UsageError("missing INPUT (a file, or - for standard input)");
  if (options.stages && format != "json")
    throw UsageError("--stages needs --format json (the stages are written into the JSON)");

  const std::string name = input == "-" ? "<stdin>" : input;
  ParsedPoints parsed;
  try {
    parsed = input == "-" ? parsePointsNamed(std::cin, name) : loadPoints(input);
  } catch (const FileError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  checkOtrSize(options.algorithm, parsed.points.size(), name);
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

  std::ostringstream out;
  if (format == "edges") {
    for (const auto& [a, b] : result.edges) out << a << " " << b << "\n";
  } else if (format == "polylines") {
    for (const auto& line : result.polylines) {
      out << (line.closed ? "closed" : "open");
      for (auto v : line.indices) out << " " << v;
      out << "\n";
    }
  } else if (format == "json") {
    writeJson(out, result);
  } else {
    writeSvg(out, parsed.points, result);
  }
  emit(out.str());
  return 0;
}

// Options shared by `bench` and `bench-edits`; `edits` is only accepted by the latter.
struct BenchOptions {
  std::vector<std::size_t> sizes;
  std::vector<std::string> ids{"cncur"};
  int repeats = 3;
  int edits = 1000;
  std::string shape = "curve";
};

// Nullopt when --help was asked for.
std::optional<BenchOptions> parseBenchOptions(int argc, char** argv, const std::string& name,
                                              std::vector<std::size_t> sizes, bool acceptsEdits) {
  BenchOptions o;
  o.sizes = std::move(sizes);
  Command command{name,
                  {{"--sizes",
                    [&](const std::string& v) {
                      o.sizes.clear();
                      for (const std::string& item : cli::splitList(v))
                        o.sizes.push_back(cli::parseCount("--sizes", item));
                    }},
                   {"--algorithms", [&](const std::string& v) { o.ids = cli::splitList(v); }},
                   {"--repeats",
                    [&](const std::string& v) { o.repeats = cli::parsePositive("--repeats", v); }}},
                  nullptr,
                  {}};
  if (acceptsEdits)
    command.options.emplace_back(
        "--edits", [&](const std::string& v) { o.edits = cli::parsePositive("--edits", v); });
  else
    command.options.emplace_back("--shape", [&](const std::string& v) { o.shape = v; });
  if (!cli::parseArguments(command, argc, argv)) return std::nullopt;
  return o;
}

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

void writeEditTimes(std::ostream& out, const EditTimes& t) {
  json::ObjectWriter(out)
      .field("median", t.median)
      .field("p99", t.p99)
      .field("max", t.max)
      .field("samples", t.samples)
      .close();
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

// ---- recurve dataset / recurve eval ----------------------------------------------------

int runDataset(int argc, char** argv) {
  std::string outdir;
  std::uint64_t seed = kDefaultDatasetSeed;
  bool force = false;
  Command command{
      "dataset",
      {{"--seed", [&](const std::string& v) { seed = cli::parseUnsigned64("--seed", v); }}},
      nullptr,
      {&outdir}};
  command.flags.emplace_back("--force", [&] { force = true; });
  if (!cli::parseArguments(command, argc, argv)) {
    printHelp(std::cout);
    return 0;
  }
  if (outdir.empty()) throw UsageError("missing OUTDIR");
  // An earlier dataset (or anything else) in OUTDIR is not written over unasked; an empty
  // folder, such as one from mktemp -d, is fine.
  namespace fs = std::filesystem;
  std::error_code failure;
  const fs::file_status status = fs::status(outdir, failure);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) throw Error(outdir + ": exists and is not a directory");
    if (!force && !fs::is_empty(outdir, failure))
      throw Error(outdir + ": not empty; pass --force to write the dataset over it");
  }
  const std::vector<DatasetCase> cases = generateDataset(seed);
  writeDatasetFiles(outdir, cases, seed, force ? DatasetWrite::overwrite : DatasetWrite::fresh);
  std::cerr << "recurve: wrote " << cases.size() << " cases to " << outdir << "\n";
  return 0;
}

std::string fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

std::string noiseLabel(double noise) {
  std::ostringstream out;
  out << noise;
  return out.str();
}

void writeSummary(std::ostream& out, const std::vector<EvaluationSummary>& rows,
                  const std::string& format) {
  if (format == "markdown") {
    out << "| algorithm | class | noise | cases | exact % | topology % | F1 | Hausdorff | RMS "
           "| outliers left out % | outlier precision % | ms | failed |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    // Undefined (no outliers; no point left without an edge) shows as a dash.
    auto percent = [](std::size_t of, double value) {
      return of == 0 ? std::string("–") : fixed(100 * value, 1);
    };
    for (const auto& r : rows) {
      const bool total = r.featureClass == kAllClean || r.featureClass == kAllNoisy ||
                         r.featureClass == kAllWithOutliers;
      const std::string label = total ? "**" + r.featureClass + "**" : r.featureClass;
      out << "| " << r.algorithm << " | " << label << " | " << (total ? "" : noiseLabel(r.noise))
          << " | " << r.cases << " | " << fixed(r.exactPercent, 1) << " | "
          << fixed(r.topologyPercent, 1) << " | " << fixed(r.meanF1, 3) << " | "
          << fixed(r.meanHausdorff, 4) << " | " << fixed(r.meanRms, 4) << " | "
          << percent(r.outliers, r.outlierRecall) << " | " << percent(r.leftOut, r.outlierPrecision)
          << " | " << fixed(r.meanMilliseconds, 2) << " | " << r.failures << " |\n";
    }
  } else if (format == "csv") {
    out << "algorithm,class,noise,cases,exact,exact_percent,topology,topology_percent,precision,"
           "recall,f1,hausdorff,rms,outliers,outliers_left_out,left_out,outlier_recall,"
           "outlier_precision,milliseconds,failures\n"
        << std::setprecision(10);
    for (const auto& r : rows) {
      out << r.algorithm << "," << r.featureClass << "," << r.noise << "," << r.cases << ","
          << r.exact << "," << r.exactPercent << "," << r.topologyCorrect << ","
          << r.topologyPercent << "," << r.meanPrecision << "," << r.meanRecall << "," << r.meanF1
          << "," << r.meanHausdorff << "," << r.meanRms << "," << r.outliers << ","
          << r.outliersLeftOut << "," << r.leftOut << "," << r.outlierRecall << ","
          << r.outlierPrecision << "," << r.meanMilliseconds << "," << r.failures << "\n";
    }
  }
}

void writeJsonSummaryRow(std::ostream& out, const EvaluationSummary& r) {
  json::ObjectWriter(out)
      .field("algorithm", r.algorithm)
      .field("class", r.featureClass)
      .field("noise", r.noise)
      .field("cases", r.cases)
      .field("exact", r.exact)
      .field("exactPercent", r.exactPercent)
      .field("topology", r.topologyCorrect)
      .field("topologyPercent", r.topologyPercent)
      .field("precision", r.meanPrecision)
      .field("recall", r.meanRecall)
      .field("f1", r.meanF1)
      .field("hausdorff", r.meanHausdorff)
      .field("rms", r.meanRms)
      .field("outliers", r.outliers)
      .field("outliersLeftOut", r.outliersLeftOut)
      .field("leftOut", r.leftOut)
      .field("outlierRecall", r.outlierRecall)
      .field("outlierPrecision", r.outlierPrecision)
      .field("milliseconds", r.meanMilliseconds)
      .field("failures", r.failures)
      .close();
}

void writeJsonCase(std::ostream& out, const DatasetCase& c, const CaseEvaluation& e) {
  const Metrics& m = e.metrics;
  json::ObjectWriter row(out);
  row.field("case", c.name)
      .field("class", c.featureClass)
      .field("shape", c.shape)
      .field("sampling", c.sampling)
      .field("noise", c.noise)
      .field("algorithm", e.algorithm)
      .field("exact", m.exact)
      .field("precision", m.precision)
      .field("recall", m.recall)
      .field("f1", m.f1)
      .field("hausdorff", m.hausdorff)
      .field("rms", m.rms)
      .field("edges", m.edges)
      .field("truthEdges", m.truthEdges)
      .field("curves", m.curves)
      .field("truthCurves", m.truthCurves)
      .field("openEnds", m.openEnds)
      .field("truthOpenEnds", m.truthOpenEnds)
      .field("manifold", m.manifold)
      .field("components", m.components)
      .field("truthComponents", m.truthComponents)
      .field("cycles", m.cycles)
      .field("truthCycles", m.truthCycles)
      .field("topologyCorrect", m.topologyCorrect)
      .field("milliseconds", e.milliseconds);
  if (!e.error.empty()) row.field("error", e.error);
  row.close();
}

void writeCaseTable(std::ostream& out, const std::vector<DatasetCase>& cases,
                    const std::vector<CaseEvaluation>& results, const std::string& format) {
  if (format == "markdown") {
    out << "| algorithm | exact | topology | precision | recall | F1 | Hausdorff | RMS | "
           "pieces (truth) | cycles (truth) | curves (truth) | open ends (truth) | manifold | ms "
           "|\n"
           "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
    for (const auto& e : results) {
      const Metrics& m = e.metrics;
      out << "| " << e.algorithm << " | " << (e.error.empty() ? (m.exact ? "yes" : "no") : "failed")
          << " | " << (m.topologyCorrect ? "yes" : "no") << " | " << fixed(m.precision, 3) << " | "
          << fixed(m.recall, 3) << " | " << fixed(m.f1, 3) << " | " << fixed(m.hausdorff, 4)
          << " | " << fixed(m.rms, 4) << " | " << m.components << " (" << m.truthComponents
          << ") | " << m.cycles << " (" << m.truthCycles << ") | " << m.curves << " ("
          << m.truthCurves << ") | " << m.openEnds << " (" << m.truthOpenEnds << ") | "
          << (m.manifold ? "yes" : "no") << " | " << fixed(e.milliseconds, 2) << " |\n";
    }
  } else if (format == "csv") {
    out << "algorithm,exact,topology,precision,recall,f1,hausdorff,rms,components,"
           "truth_components,cycles,truth_cycles,curves,truth_curves,open_ends,truth_open_ends,"
           "manifold,milliseconds,error\n"
        << std::setprecision(10);
    for (const auto& e : results) {
      const Metrics& m = e.metrics;
      out << e.algorithm << "," << m.exact << "," << m.topologyCorrect << "," << m.precision << ","
          << m.recall << "," << m.f1 << "," << m.hausdorff << "," << m.rms << "," << m.components
          << "," << m.truthComponents << "," << m.cycles << "," << m.truthCycles << "," << m.curves
          << "," << m.truthCurves << "," << m.openEnds << "," << m.truthOpenEnds << ","
          << m.manifold << "," << e.milliseconds << "," << json::quote(e.error) << "\n";
    }
  } else {
    out << std::setprecision(10) << "{\"cases\":[";
    for (std::size_t i = 0; i < results.size(); ++i) {
      out << (i ? ",\n" : "\n");
      writeJsonCase(out, cases[results[i].caseIndex], results[i]);
    }
    out << "\n]}\n";
  }
}

// One item of `eval --algorithms`: `ID` or `ID:NAME=VALUE[:NAME=VALUE...]`, labelled
// `ID (NAME=VALUE; ...)` with the values as written. Malformed text is an Error naming
// the token (exit code 2, as for an unknown id or parameter, which the core reports).
EvaluationRun parseEvaluationRun(const std::string& spec) {
  std::vector<std::string> tokens;
  std::stringstream ss(spec);
  for (std::string token; std::getline(ss, token, ':');) tokens.push_back(token);
  if (!spec.empty() && spec.back() == ':') tokens.emplace_back();
  EvaluationRun run;
  run.options.algorithm = tokens.empty() ? "" : tokens[0];
  if (run.options.algorithm.empty())
    throw Error("algorithm spec '" + spec + "' has no algorithm id before ':'");
  std::string shown;
  for (std::size_t k = 1; k < tokens.size(); ++k) {
    const std::string& token = tokens[k];
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == token.size())
      throw Error("bad parameter '" + token + "' in algorithm spec '" + spec +
                  "': expected NAME=VALUE");
    const std::string name = token.substr(0, eq), text = token.substr(eq + 1);
    double value = 0;
    if (!cli::toNumber(text, value))
      throw Error("bad parameter '" + token + "' in algorithm spec '" + spec + "': '" + text +
                  "' is not a number");
    if (!run.options.params.emplace(name, value).second)
      throw Error("parameter '" + name + "' given twice in algorithm spec '" + spec + "'");
    shown += (shown.empty() ? "" : "; ") + name + "=" + text;
  }
  run.label = run.options.algorithm + (shown.empty() ? "" : " (" + shown + ")");
  return run;
}

int runEval(int argc, char** argv) {
  std::string format = "markdown", truthFile, input;
  std::vector<std::string> ids;
  for (const auto& a : algorithms()) ids.push_back(a.id);
  std::string idsOption;  // --algorithm and --algorithms are one option under two names
  auto setIds = [&](const std::string& option) {
    return [&ids, &idsOption, option](const std::string& v) {
      if (!idsOption.empty())
        throw Error("eval options " + idsOption + " and " + option + " both given; give one");
      idsOption = option;
      ids = cli::splitList(v);
      if (ids.empty()) throw UsageError(option + " needs at least one algorithm id");
    };
  };
  Command command{"eval",
                  {{"--algorithms", setIds("--algorithms")},
                   {"--algorithm", setIds("--algorithm")},
                   {"--format",
                    [&](const std::string& v) {
                      if (v != "markdown" && v != "csv" && v != "json")
                        throw UsageError("unknown eval format '" + v + "'");
                      format = v;
                    }},
                   {"--truth", [&](const std::string& v) { truthFile = v; }}},
                  nullptr,
                  {&input}};
  if (!cli::parseArguments(command, argc, argv)) {
    printHelp(std::cout);
    return 0;
  }
  if (input.empty())
    throw UsageError(truthFile.empty() ? "missing DATASET_DIR" : "missing POINTS.xy");
  std::vector<EvaluationRun> runs;
  for (const std::string& spec : ids) runs.push_back(parseEvaluationRun(spec));

  std::vector<DatasetCase> cases;
  try {
    if (truthFile.empty()) {
      cases = loadDataset(input);
    } else {
      DatasetCase c;
      c.name = std::filesystem::path(input).stem().string();
      c.points = loadPoints(input).points;
      c.truth = loadEdges(truthFile);
      c.outliers = truthOutliers(c.points, c.truth);
      cases.push_back(std::move(c));
    }
  } catch (const FileError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  // Asked for by name, otr over its limit stops the run; in the default list (every
  // algorithm) it is left out of those cases only, with a note, and scored on the rest.
  const bool chosen = !idsOption.empty();
  std::vector<std::vector<std::size_t>> caseSets(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<std::string> skipped;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const DatasetCase& c = cases[i];
      if (chosen || runs[r].options.algorithm != "otr" || c.points.size() <= kOtrMaxPoints)
        caseSets[r].push_back(i);
      else
        skipped.push_back(c.name + " (" + std::to_string(c.points.size()) + " points)");
      if (chosen)
        checkOtrSize(runs[r].options.algorithm, c.points.size(),
                     truthFile.empty() ? input + ": case " + c.name : input);
    }
    if (!skipped.empty()) {
      std::cerr << "note: " << runs[r].label << " skipped on " << skipped.size() << " of "
                << cases.size() << " cases, over the " << kOtrMaxPoints
                << " points it takes on the command line:";
      for (const std::string& name : skipped) std::cerr << " " << name;
      std::cerr << "\n";
    }
  }

  std::vector<CaseEvaluation> results;
  try {
    // With no cases this only checks every run's id and parameters, so that a bad one
    // stops the command before any algorithm runs.
    evaluateDataset({}, runs);
    // Run by run, each on its own cases, with indices mapped back into `cases`.
    for (std::size_t r = 0; r < runs.size(); ++r) {
      std::vector<DatasetCase> subset;
      const bool all = caseSets[r].size() == cases.size();
      if (!all)
        for (const std::size_t i : caseSets[r]) subset.push_back(cases[i]);
      const std::vector<DatasetCase>& these = all ? cases : subset;
      auto part = evaluateDataset(these, {runs[r]}, [&](const CaseEvaluation& e) {
        if (!e.error.empty()) {
          std::cerr << "warning: " << e.algorithm << " failed on " << these[e.caseIndex].name
                    << ": " << e.error << "\n";
        }
      });
      for (CaseEvaluation& e : part) {
        e.caseIndex = caseSets[r][e.caseIndex];
        results.push_back(std::move(e));
      }
    }
  } catch (const InputError& e) {  // bad points or truth: name the file
    std::cerr << (truthFile.empty() ? input : input + " / " + truthFile) << ": " << e.what()
              << "\n";
    return 2;
  }

  std::ostringstream out;
  if (!truthFile.empty()) {
    writeCaseTable(out, cases, results, format);
  } else if (format == "json") {
    out << std::setprecision(10) << "{\"summary\":[";
    const auto summary = summariseEvaluation(cases, results);
    for (std::size_t i = 0; i < summary.size(); ++i) {
      out << (i ? ",\n" : "\n");
      writeJsonSummaryRow(out, summary[i]);
    }
    out << "\n],\"cases\":[";
    for (std::size_t i = 0; i < results.size(); ++i) {
      out << (i ? ",\n" : "\n");
      writeJsonCase(out, cases[results[i].caseIndex], results[i]);
    }
    out << "\n]}\n";
  } else {
    writeSummary(out, summariseEvaluation(cases, results), format);
  }
  emit(out.str());
  return 0;
}

int runAlgorithms() {
  for (const auto& a : algorithms()) {
    std::cout << a.id << "\t" << a.name << "\t" << a.description << "\t"
              << (a.incremental ? "incremental" : "global") << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  try {
    const std::string command = argc > 1 ? argv[1] : "";
    const auto run = [&]() -> int {
      if (command == "--help" || command == "-h" || command == "help") {
        printHelp(std::cout);
        return 0;
      }
      if (command == "reconstruct") return runReconstruct(argc, argv);
      if (command == "algorithms") return runAlgorithms();
      if (command == "bench") return runBench(argc, argv);
      if (command == "bench-edits") return runBenchEdits(argc, argv);
      if (command == "dataset") return runDataset(argc, argv);
      if (command == "eval") return runEval(argc, argv);
      throw UsageError(command.empty() ? "missing command" : "unknown command '" + command + "'");
    };
    const int status = run();
    checkStdout();
    return status;
  } catch (const UsageError& e) {
    std::cerr << "recurve: " << e.what() << "\nTry 'recurve --help'.\n";
    return 64;
  } catch (const WriteError& e) {
    std::cerr << "recurve: " << e.what() << "\n";
    return 1;
  } catch (const recurve::Error& e) {  // e.g. unknown algorithm or parameter out of range
    std::cerr << "recurve: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "recurve: " << e.what() << "\n";
    return 1;
  }
}
