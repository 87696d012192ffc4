#include "recurve/point_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace recurve {
namespace {

// Reads lines of at most kMaxLineBytes from at most kMaxInputBytes of a stream, straight
// from its buffer so that a line without end is never held whole.
class LineReader {
 public:
  explicit LineReader(std::istream& in) : buffer_(in.rdbuf()) {}

  // The next line without its '\n'; false at the end. A last line without '\n' counts.
  bool next(std::string& line) {
    line.clear();
    if (!buffer_ || ended_) return false;
    ++lineNo_;
    for (;;) {
      const int c = buffer_->sbumpc();
      if (c == std::char_traits<char>::eof()) {
        ended_ = true;
        return !line.empty();
      }
      if (++bytes_ > kMaxInputBytes)
        throw ParseError(
            "input is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB, the limit",
            lineNo_);
      if (c == '\n') return true;
      if (line.size() == kMaxLineBytes)
        throw ParseError("line is longer than " + std::to_string(kMaxLineBytes) +
                             " bytes, the limit: '" + excerptLine(line) + "'",
                         lineNo_);
      line += static_cast<char>(c);
    }
  }

  std::size_t lineNo() const { return lineNo_; }

 private:
  std::streambuf* buffer_;
  bool ended_ = false;
  std::size_t lineNo_ = 0;
  std::uint64_t bytes_ = 0;
};

bool isControl(unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7F; }

// Strips a trailing CR and, on the first line, a UTF-8 byte order mark, then refuses
// control bytes: strtod would stop at a NUL and read "1\0009" as 1.
void normaliseLine(std::string& line, std::size_t lineNo) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (lineNo == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
  const auto bad = std::find_if(line.begin(), line.end(),
                                [](char c) { return isControl(static_cast<unsigned char>(c)); });
  if (bad != line.end()) {
    char code[8];
    std::snprintf(code, sizeof code, "\\x%02X", static_cast<unsigned char>(*bad));
    throw ParseError("control byte " + std::string(code) + " in '" + excerptLine(line) + "'",
                     lineNo);
  }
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
  return end != text.c_str() && end == text.c_str() + text.size();
}

// Calls `line(text, lineNo)` for each line that is neither blank nor a comment.
template <typename Line>
void forEachDataLine(std::istream& in, Line line) {
  LineReader reader(in);
  std::string text;
  while (reader.next(text)) {
    const std::size_t lineNo = reader.lineNo();
    if (skippable(text)) continue;
    normaliseLine(text, lineNo);
    if (skippable(text)) continue;  // a BOM alone
    line(text, lineNo);
  }
}

}  // namespace

std::string excerptLine(const std::string& line) {
  constexpr std::size_t kMaxChars = 60;
  std::string out;
  for (const char ch : line) {
    const auto c = static_cast<unsigned char>(ch);
    std::string piece(1, ch);
    if (c == '\\') {
      piece = "\\\\";
    } else if (c < 0x20 || c > 0x7E) {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02X", c);
      piece = code;
    }
    if (out.size() + piece.size() > kMaxChars) return out + "...";
    out += piece;
  }
  return out;
}

ParsedPoints parsePoints(std::istream& in) {
  ParsedPoints out;
  forEachDataLine(in, [&](const std::string& line, std::size_t lineNo) {
    const auto f = fields(line);
    if (f.size() != 2) {
      throw ParseError("expected two numbers `x y`, found " + std::to_string(f.size()) +
                           " fields: '" + excerptLine(line) + "'",
                       lineNo);
    }
    Point p;
    if (!parseNumber(f[0], p.x) || !parseNumber(f[1], p.y)) {
      throw ParseError("not a number pair: '" + excerptLine(line) + "'", lineNo);
    }
    if (out.points.size() == kMaxInputPoints)
      throw ParseError("more than " + std::to_string(kMaxInputPoints) + " points, the limit",
                       lineNo);
    out.points.push_back(p);
    out.lines.push_back(lineNo);
  });
  return out;
}

std::vector<Edge> parseEdges(std::istream& in) {
  std::vector<Edge> out;
  forEachDataLine(in, [&](const std::string& line, std::size_t lineNo) {
    const auto f = fields(line);
    double a = 0, b = 0;
    auto isIndex = [](double v) { return v >= 0 && v <= 4294967295.0 && v == std::floor(v); };
    if (f.size() != 2 || !parseNumber(f[0], a) || !parseNumber(f[1], b) || !isIndex(a) ||
        !isIndex(b) || a == b) {
      throw ParseError("expected an edge `i j` of two different non-negative integers: '" +
                           excerptLine(line) + "'",
                       lineNo);
    }
    if (out.size() == kMaxInputEdges)
      throw ParseError("more than " + std::to_string(kMaxInputEdges) + " edges, the limit", lineNo);
    const auto i = static_cast<std::uint32_t>(a), j = static_cast<std::uint32_t>(b);
    out.emplace_back(std::min(i, j), std::max(i, j));
  });
  return out;
}

namespace {

std::string reason(int error) { return error ? std::strerror(error) : "input/output error"; }

// Runs `parse` on a stream named `name` in errors, adding the line to parse errors. A
// failed read (libstdc++'s file buffer throws) is a FileError too, never a short file.
template <typename Parse>
auto parseNamed(std::istream& in, const std::string& name, Parse parse) {
  try {
    return parse(in);
  } catch (const ParseError& e) {
    throw FileError(name + ":" + std::to_string(e.line()) + ": " + e.what());
  } catch (const std::ios_base::failure& e) {
    throw FileError(name + ": read error: " + (e.code() ? e.code().message() : e.what()));
  }
}

template <typename Parse>
auto loadFile(const std::string& path, Parse parse) {
  namespace fs = std::filesystem;
  std::error_code failure;
  const fs::file_status status = fs::status(path, failure);
  // Opening a directory succeeds and reads as empty, which would pass for no points.
  if (fs::is_directory(status)) throw FileError(path + ": is a directory");
  if (fs::is_regular_file(status)) {
    const auto size = fs::file_size(path, failure);
    if (!failure && size > kMaxInputBytes)
      throw FileError(path + ": " + std::to_string(size) + " bytes, more than the " +
                      std::to_string(kMaxInputBytes >> 20) + " MiB limit");
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path + ": cannot open file: " + reason(errno));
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
