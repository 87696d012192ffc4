// recurve: the native command-line tool. Parses arguments and formats output only; all
// reconstruction logic lives in the core library.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include "recurve/benchmark.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"

namespace {

using namespace recurve;

void printHelp(std::ostream& out) {
  out << "Usage:\n"
         "  recurve reconstruct [--algorithm ID] [--delta D] [--PARAM VALUE ...]\n"
         "                      [--format edges|polylines|json|svg] INPUT|-\n"
         "  recurve algorithms      list algorithms and their parameters\n"
         "  recurve bench [--sizes N,N,...] [--algorithms a,b,...] [--repeats R]\n"
         "                          time reconstruct() and the Delaunay triangulation alone on\n"
         "                          points along a closed curve; one JSON object per line\n"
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
  std::ifstream file;
  if (input != "-") {
    file.open(input);
    if (!file) {
      std::cerr << name << ": cannot open file\n";
      return 2;
    }
  }
  ParsedPoints parsed;
  try {
    parsed = parsePoints(input == "-" ? std::cin : file);
  } catch (const ParseError& e) {
    std::cerr << name << ":" << e.line() << ": " << e.what() << "\n";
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

int runBench(int argc, char** argv) {
  std::vector<std::string> sizes{"1000", "10000", "100000", "1000000"}, ids{"cncur"};
  int repeats = 3;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw UsageError(arg + " needs a value");
    const std::string value = argv[++i];
    if (arg == "--sizes")
      sizes = splitList(value);
    else if (arg == "--algorithms")
      ids = splitList(value);
    else if (arg == "--repeats")
      repeats = std::max(1, std::atoi(value.c_str()));
    else
      throw UsageError("unknown bench option '" + arg + "'");
  }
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

int runAlgorithms() {
  for (const auto& a : algorithms()) {
    std::cout << a.id << "\t" << a.name << "\t" << a.description << "\n";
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
