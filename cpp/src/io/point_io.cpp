#include "recurve/point_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>

namespace recurve {
namespace {

// Strips a trailing CR and, on the first line, a UTF-8 byte order mark.
void normaliseLine(std::string& line, std::size_t lineNo) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (lineNo == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
}

bool skippable(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos || line[first] == '#';
}

// Splits on whitespace and commas.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',') {
      if (!cur.empty()) out.push_back(std::move(cur)), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

bool parseNumber(const std::string& text, double& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  // Overflow to ±inf is kept (validation reports it); an empty or partial parse is not.
  return end != text.c_str() && *end == '\0';
}

}  // namespace

ParsedPoints parsePoints(std::istream& in) {
  ParsedPoints out;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    normaliseLine(line, lineNo);
    if (skippable(line)) continue;
    const auto f = fields(line);
    if (f.size() != 2) {
      throw ParseError("expected two numbers `x y`, found " + std::to_string(f.size()) + " fields",
                       lineNo);
    }
    Point p;
    if (!parseNumber(f[0], p.x) || !parseNumber(f[1], p.y)) {
      throw ParseError("not a number pair: '" + line + "'", lineNo);
    }
    out.points.push_back(p);
    out.lines.push_back(lineNo);
  }
  return out;
}

std::vector<Edge> parseEdges(std::istream& in) {
  std::vector<Edge> out;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    normaliseLine(line, lineNo);
    if (skippable(line)) continue;
    const auto f = fields(line);
    double a = 0, b = 0;
    auto isIndex = [](double v) { return v >= 0 && v <= 4294967295.0 && v == std::floor(v); };
    if (f.size() != 2 || !parseNumber(f[0], a) || !parseNumber(f[1], b) || !isIndex(a) ||
        !isIndex(b) || a == b) {
      throw ParseError("expected an edge `i j` of two different non-negative integers", lineNo);
    }
    const auto i = static_cast<std::uint32_t>(a), j = static_cast<std::uint32_t>(b);
    out.emplace_back(std::min(i, j), std::max(i, j));
  }
  return out;
}

namespace {

// Runs `parse` on a stream named `name` in errors, adding the line to parse errors.
template <typename Parse>
auto parseNamed(std::istream& in, const std::string& name, Parse parse) {
  try {
    return parse(in);
  } catch (const ParseError& e) {
    throw FileError(name + ":" + std::to_string(e.line()) + ": " + e.what());
  }
}

template <typename Parse>
auto loadFile(const std::string& path, Parse parse) {
  std::ifstream in(path);
  if (!in) throw FileError(path + ": cannot open file");
  return parseNamed(in, path, parse);
}

ParsedPoints readPoints(std::istream& in) { return parsePoints(in); }
std::vector<Edge> readEdges(std::istream& in) { return parseEdges(in); }

}  // namespace

ParsedPoints parsePointsNamed(std::istream& in, const std::string& name) {
  return parseNamed(in, name, readPoints);
}

ParsedPoints loadPoints(const std::string& path) { return loadFile(path, readPoints); }

std::vector<Edge> loadEdges(const std::string& path) { return loadFile(path, readEdges); }

}  // namespace recurve
