// recurve: the native command-line tool. Parses arguments and formats output only; all
// reconstruction logic lives in the core library.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "recurve/benchmark.hpp"
#include "recurve/dataset.hpp"
#include "recurve/evaluation.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"

namespace {

using namespace recurve;

void printHelp(std::ostream& out) {
  out << "Usage:\n"
         "  recurve reconstruct [--algorithm ID] [--delta D] [--PARAM VALUE ...]\n"
         "                      [--format edges|polylines|json|svg] INPUT|-\n"
         "  recurve algorithms      list algorithms: id, name, description and whether a live\n"
         "                          session updates in place (incremental) or recomputes (global)\n"
         "  recurve bench [--sizes N,N,...] [--algorithms a,b,...] [--repeats R]\n"
         "                          time reconstruct() and the Delaunay triangulation alone on\n"
         "                          points along a closed curve; one JSON object per line\n"
         "  recurve bench-edits [--sizes N,N,...] [--algorithms a,b,...] [--edits E]\n"
         "                      [--repeats R]\n"
         "                          time Session edits on the same points: median, 99th\n"
         "                          percentile and max ms per move, single-point insert and\n"
         "                          remove (each with its changes()), against reconstruct()\n"
         "                          from scratch; one JSON object per line\n"
         "  recurve dataset OUTDIR [--seed S]\n"
         "                          write the ground-truth benchmark: NAME.xy, NAME.gt (`i j`\n"
         "                          per line, 0-based) and index.json (class, noise, sampling)\n"
         "  recurve eval DATASET_DIR [--algorithms a,b,...] [--format markdown|csv|json]\n"
         "                          run every algorithm on every case of a dataset; per\n"
         "                          algorithm and feature class: percent exact, mean F1,\n"
         "                          Hausdorff and RMS distance (fraction of the bounding-box\n"
         "                          diagonal) and time. An algorithm may carry parameters,\n"
         "                          ID:NAME=VALUE[:NAME=VALUE...] (e.g. cncur:delta=1.8),\n"
         "                          reported as `ID (NAME=VALUE; ...)`; without, defaults\n"
         "  recurve eval --truth FILE.gt [--algorithm A] [--format ...] POINTS.xy\n"
         "                          the same metrics for one point set\n"
         "  recurve --help\n\n"
         "INPUT is text, one point per line: `x y`, separated by whitespace or a comma.\n"
         "Blank lines and lines starting with '#' are skipped. '-' reads standard input.\n\n"
         "Formats:\n"
         "  edges      `i j` per line: 0-based indices of the points in input order, i<j, sorted\n"
         "             (default)\n"
         "  polylines  one chain per line: `closed|open i j k ...`\n"
         "  json       {\"edges\": [[i,j],...], \"polylines\": [...], \"stats\": {...}}\n"
         "  svg        the points and the curves as an SVG drawing\n\n"
         "Bad input is reported as `file:line: message` on standard error, exit code 2.\n\n"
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

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void writeJson(std::ostream& out, const Result& r) {
  out << "{\"edges\":[";
  for (std::size_t i = 0; i < r.edges.size(); ++i) {
    out << (i ? "," : "") << "[" << r.edges[i].first << "," << r.edges[i].second << "]";
  }
  out << "],\"polylines\":[";
  for (std::size_t i = 0; i < r.polylines.size(); ++i) {
    out << (i ? "," : "") << "{\"closed\":" << (r.polylines[i].closed ? "true" : "false")
        << ",\"indices\":[";
    for (std::size_t k = 0; k < r.polylines[i].indices.size(); ++k) {
      out << (k ? "," : "") << r.polylines[i].indices[k];
    }
    out << "]}";
  }
  out << "],\"stats\":{\"points\":" << r.stats.points
      << ",\"duplicatesMerged\":" << r.stats.duplicatesMerged << ",\"edges\":" << r.stats.edges
      << ",\"curves\":" << r.stats.curves << ",\"milliseconds\":" << r.stats.milliseconds
      << "},\"warnings\":[";
  for (std::size_t i = 0; i < r.warnings.size(); ++i) {
    out << (i ? "," : "") << std::quoted(r.warnings[i]);
  }
  out << "]}\n";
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

// Points or edges from a file, with parse errors reported as `file:line: message`.
struct LoadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs `parse` on a stream named `name` in errors, adding the line to parse errors.
template <typename Parse>
auto parseNamed(std::istream& in, const std::string& name, Parse parse) {
  try {
    return parse(in);
  } catch (const ParseError& e) {
    throw LoadError(name + ":" + std::to_string(e.line()) + ": " + e.what());
  }
}

template <typename Parse>
auto loadFile(const std::string& path, Parse parse) {
  std::ifstream in(path);
  if (!in) throw LoadError(path + ": cannot open file");
  return parseNamed(in, path, parse);
}

const auto readPoints = [](std::istream& in) { return parsePoints(in); };

ParsedPoints loadPoints(const std::string& path) { return loadFile(path, readPoints); }

std::vector<Edge> loadEdges(const std::string& path) {
  return loadFile(path, [](std::istream& in) { return parseEdges(in); });
}

int runReconstruct(int argc, char** argv) {
  Options options;
  std::string format = "edges", input;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      printHelp(std::cout);
      return 0;
    } else if (arg == "--algorithm") {
      options.algorithm = value();
    } else if (arg == "--format") {
      format = value();
      if (format != "edges" && format != "polylines" && format != "json" && format != "svg") {
        throw UsageError("unknown format '" + format + "'");
      }
    } else if (arg.rfind("--", 0) == 0 && arg.size() > 2) {
      const std::string name = arg.substr(2), text = value();
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end)
        throw UsageError(arg + " needs a number, got '" + text + "'");
      options.params[name] = v;
    } else if (input.empty()) {
      input = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'");
    }
  }
  if (input.empty()) throw UsageError("missing INPUT (a file, or - for standard input)");

  const std::string name = input == "-" ? "<stdin>" : input;
  ParsedPoints parsed;
  try {
    parsed = input == "-" ? parseNamed(std::cin, name, readPoints) : loadPoints(input);
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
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
  std::cout << out.str();
  return 0;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Options shared by `bench` and `bench-edits`; `edits` is only accepted by the latter.
struct BenchOptions {
  std::vector<std::string> sizes;
  std::vector<std::string> ids{"cncur"};
  int repeats = 3;
  int edits = 1000;
};

BenchOptions parseBenchOptions(int argc, char** argv, const std::string& command,
                               std::vector<std::string> sizes, bool acceptsEdits) {
  BenchOptions o;
  o.sizes = std::move(sizes);
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw UsageError(arg + " needs a value");
    const std::string value = argv[++i];
    if (arg == "--sizes")
      o.sizes = splitList(value);
    else if (arg == "--algorithms")
      o.ids = splitList(value);
    else if (arg == "--repeats")
      o.repeats = std::max(1, std::atoi(value.c_str()));
    else if (acceptsEdits && arg == "--edits")
      o.edits = std::max(1, std::atoi(value.c_str()));
    else
      throw UsageError("unknown " + command + " option '" + arg + "'");
  }
  return o;
}

int runBench(int argc, char** argv) {
  const BenchOptions o =
      parseBenchOptions(argc, argv, "bench", {"1000", "10000", "100000", "1000000"}, false);
  const auto& sizes = o.sizes;
  const auto& ids = o.ids;
  const int repeats = o.repeats;
  for (const auto& size : sizes) {
    const auto n = static_cast<std::size_t>(std::strtod(size.c_str(), nullptr));
    const auto points = benchmarkCurve(n);
    for (const auto& id : ids) {
      Options options;
      options.algorithm = id;
      const auto t = benchmarkAlgorithm(points, options, n >= 1000000 ? 1 : repeats);
      std::cout << "{\"n\":" << n << ",\"algorithm\":\"" << id
                << "\",\"delaunayMilliseconds\":" << t.delaunayMilliseconds
                << ",\"reconstructMilliseconds\":" << t.reconstructMilliseconds
                << ",\"edges\":" << t.edges << "}" << std::endl;
    }
  }
  return 0;
}

int runBenchEdits(int argc, char** argv) {
  const BenchOptions o =
      parseBenchOptions(argc, argv, "bench-edits", {"10000", "100000", "1000000"}, true);
  const auto& sizes = o.sizes;
  const auto& ids = o.ids;
  const int edits = o.edits, repeats = o.repeats;
  auto times = [](const EditTimes& t) {
    std::ostringstream out;
    out << "{\"median\":" << t.median << ",\"p99\":" << t.p99 << ",\"max\":" << t.max
        << ",\"samples\":" << t.samples << "}";
    return out.str();
  };
  for (const auto& size : sizes) {
    const auto n = static_cast<std::size_t>(std::strtod(size.c_str(), nullptr));
    const auto points = benchmarkCurve(n);
    for (const auto& id : ids) {
      Options options;
      options.algorithm = id;
      const auto t = benchmarkEdits(points, options, edits, n >= 1000000 ? 1 : repeats);
      std::cout << "{\"n\":" << n << ",\"algorithm\":\"" << id
                << "\",\"incremental\":" << (t.incremental ? "true" : "false")
                << ",\"loadMilliseconds\":" << t.loadMilliseconds
                << ",\"reconstructMilliseconds\":" << t.reconstructMilliseconds
                << ",\"move\":" << times(t.move) << ",\"insert\":" << times(t.insert)
                << ",\"remove\":" << times(t.remove) << "}" << std::endl;
    }
  }
  return 0;
}

// ---- recurve dataset / recurve eval ----------------------------------------------------

std::uint64_t parseSeed(const std::string& text) {
  char* end = nullptr;
  const unsigned long long seed = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end)
    throw UsageError("--seed needs a non-negative integer");
  return seed;
}

std::ofstream openOutput(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw Error(path.string() + ": cannot write file");
  return out;
}

int runDataset(int argc, char** argv) {
  std::string outdir;
  std::uint64_t seed = kDefaultDatasetSeed;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      printHelp(std::cout);
      return 0;
    } else if (arg == "--seed") {
      if (i + 1 >= argc) throw UsageError("--seed needs a value");
      seed = parseSeed(argv[++i]);
    } else if (arg.rfind("--", 0) == 0) {
      throw UsageError("unknown dataset option '" + arg + "'");
    } else if (outdir.empty()) {
      outdir = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'");
    }
  }
  if (outdir.empty()) throw UsageError("missing OUTDIR");
  const std::filesystem::path dir(outdir);
  std::error_code failure;
  std::filesystem::create_directories(dir, failure);
  if (failure) throw Error(outdir + ": cannot create directory: " + failure.message());
  const std::vector<DatasetCase> cases = generateDataset(seed);
  for (const DatasetCase& c : cases) {
    auto points = openOutput(dir / (c.name + ".xy"));
    writeDatasetPoints(points, c.points);
    auto truth = openOutput(dir / (c.name + ".gt"));
    writeDatasetEdges(truth, c.truth);
    if (!points || !truth) throw Error(outdir + ": write failed for case " + c.name);
  }
  auto index = openOutput(dir / "index.json");
  writeDatasetIndex(index, cases, seed);
  if (!index) throw Error(outdir + ": write failed for index.json");
  std::cerr << "recurve: wrote " << cases.size() << " cases to " << outdir << "\n";
  return 0;
}

std::vector<DatasetCase> loadDataset(const std::string& dirName) {
  const std::filesystem::path dir(dirName);
  std::ifstream indexFile(dir / "index.json");
  if (!indexFile) throw LoadError((dir / "index.json").string() + ": cannot open file");
  std::vector<DatasetCase> cases;
  for (const DatasetIndexEntry& entry : parseDatasetIndex(indexFile)) {
    DatasetCase c;
    c.name = entry.name;
    c.featureClass = entry.featureClass;
    c.shape = entry.shape;
    c.sampling = entry.sampling;
    c.noise = entry.noise;
    c.points = loadPoints((dir / (entry.name + ".xy")).string()).points;
    c.truth = loadEdges((dir / (entry.name + ".gt")).string());
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\', out += ch;
    } else if (c < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out += escaped;
    } else {
      out += ch;
    }
  }
  return out + "\"";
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
    out << "| algorithm | class | noise | cases | exact % | F1 | Hausdorff | RMS | ms | failed |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : rows) {
      const bool total = r.featureClass == kAllClean || r.featureClass == kAllNoisy;
      const std::string label = total ? "**" + r.featureClass + "**" : r.featureClass;
      out << "| " << r.algorithm << " | " << label << " | " << (total ? "" : noiseLabel(r.noise))
          << " | " << r.cases << " | " << fixed(r.exactPercent, 1) << " | " << fixed(r.meanF1, 3)
          << " | " << fixed(r.meanHausdorff, 4) << " | " << fixed(r.meanRms, 4) << " | "
          << fixed(r.meanMilliseconds, 2) << " | " << r.failures << " |\n";
    }
  } else if (format == "csv") {
    out << "algorithm,class,noise,cases,exact,exact_percent,precision,recall,f1,hausdorff,rms,"
           "milliseconds,failures\n"
        << std::setprecision(10);
    for (const auto& r : rows) {
      out << r.algorithm << "," << r.featureClass << "," << r.noise << "," << r.cases << ","
          << r.exact << "," << r.exactPercent << "," << r.meanPrecision << "," << r.meanRecall
          << "," << r.meanF1 << "," << r.meanHausdorff << "," << r.meanRms << ","
          << r.meanMilliseconds << "," << r.failures << "\n";
    }
  }
}

void writeJsonSummaryRow(std::ostream& out, const EvaluationSummary& r) {
  out << "{\"algorithm\":" << jsonString(r.algorithm) << ",\"class\":" << jsonString(r.featureClass)
      << ",\"noise\":" << r.noise << ",\"cases\":" << r.cases << ",\"exact\":" << r.exact
      << ",\"exactPercent\":" << r.exactPercent << ",\"precision\":" << r.meanPrecision
      << ",\"recall\":" << r.meanRecall << ",\"f1\":" << r.meanF1
      << ",\"hausdorff\":" << r.meanHausdorff << ",\"rms\":" << r.meanRms
      << ",\"milliseconds\":" << r.meanMilliseconds << ",\"failures\":" << r.failures << "}";
}

void writeJsonCase(std::ostream& out, const DatasetCase& c, const CaseEvaluation& e) {
  const Metrics& m = e.metrics;
  out << "{\"case\":" << jsonString(c.name) << ",\"class\":" << jsonString(c.featureClass)
      << ",\"shape\":" << jsonString(c.shape) << ",\"sampling\":" << jsonString(c.sampling)
      << ",\"noise\":" << c.noise << ",\"algorithm\":" << jsonString(e.algorithm)
      << ",\"exact\":" << (m.exact ? "true" : "false") << ",\"precision\":" << m.precision
      << ",\"recall\":" << m.recall << ",\"f1\":" << m.f1 << ",\"hausdorff\":" << m.hausdorff
      << ",\"rms\":" << m.rms << ",\"edges\":" << m.edges << ",\"truthEdges\":" << m.truthEdges
      << ",\"curves\":" << m.curves << ",\"truthCurves\":" << m.truthCurves
      << ",\"openEnds\":" << m.openEnds << ",\"truthOpenEnds\":" << m.truthOpenEnds
      << ",\"manifold\":" << (m.manifold ? "true" : "false")
      << ",\"milliseconds\":" << e.milliseconds;
  if (!e.error.empty()) out << ",\"error\":" << jsonString(e.error);
  out << "}";
}

void writeCaseTable(std::ostream& out, const std::vector<DatasetCase>& cases,
                    const std::vector<CaseEvaluation>& results, const std::string& format) {
  if (format == "markdown") {
    out << "| algorithm | exact | precision | recall | F1 | Hausdorff | RMS | curves (truth) | "
           "open ends (truth) | manifold | ms |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
    for (const auto& e : results) {
      const Metrics& m = e.metrics;
      out << "| " << e.algorithm << " | " << (e.error.empty() ? (m.exact ? "yes" : "no") : "failed")
          << " | " << fixed(m.precision, 3) << " | " << fixed(m.recall, 3) << " | "
          << fixed(m.f1, 3) << " | " << fixed(m.hausdorff, 4) << " | " << fixed(m.rms, 4) << " | "
          << m.curves << " (" << m.truthCurves << ") | " << m.openEnds << " (" << m.truthOpenEnds
          << ") | " << (m.manifold ? "yes" : "no") << " | " << fixed(e.milliseconds, 2) << " |\n";
    }
  } else if (format == "csv") {
    out << "algorithm,exact,precision,recall,f1,hausdorff,rms,curves,truth_curves,open_ends,"
           "truth_open_ends,manifold,milliseconds,error\n"
        << std::setprecision(10);
    for (const auto& e : results) {
      const Metrics& m = e.metrics;
      out << e.algorithm << "," << m.exact << "," << m.precision << "," << m.recall << "," << m.f1
          << "," << m.hausdorff << "," << m.rms << "," << m.curves << "," << m.truthCurves << ","
          << m.openEnds << "," << m.truthOpenEnds << "," << m.manifold << "," << e.milliseconds
          << "," << jsonString(e.error) << "\n";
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
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end)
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
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      printHelp(std::cout);
      return 0;
    } else if (arg == "--algorithms" || arg == "--algorithm") {
      ids = splitList(value());
      if (ids.empty()) throw UsageError(arg + " needs at least one algorithm id");
    } else if (arg == "--format") {
      format = value();
      if (format != "markdown" && format != "csv" && format != "json")
        throw UsageError("unknown eval format '" + format + "'");
    } else if (arg == "--truth") {
      truthFile = value();
    } else if (arg.rfind("--", 0) == 0) {
      throw UsageError("unknown eval option '" + arg + "'");
    } else if (input.empty()) {
      input = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'");
    }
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
      cases.push_back(std::move(c));
    }
  } catch (const LoadError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }

  std::vector<CaseEvaluation> results;
  try {
    results = evaluateDataset(cases, runs, [&](const CaseEvaluation& e) {
      if (!e.error.empty()) {
        std::cerr << "warning: " << e.algorithm << " failed on " << cases[e.caseIndex].name << ": "
                  << e.error << "\n";
      }
    });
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
  std::cout << out.str();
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
  } catch (const UsageError& e) {
    std::cerr << "recurve: " << e.what() << "\nTry 'recurve --help'.\n";
    return 64;
  } catch (const recurve::Error& e) {  // e.g. unknown algorithm or parameter out of range
    std::cerr << "recurve: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "recurve: " << e.what() << "\n";
    return 1;
  }
}
