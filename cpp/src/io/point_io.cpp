#include "recurve/point_io.hpp"

#include <algorithm>
#include <cctype>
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
// from its buffer so that a line without end is never held whole. The text is UTF-8, or
// UTF-16 (either byte order) when it starts with that byte order mark, decoded here to
// UTF-8; LF, CRLF and a lone CR each end a line. The app reads files by the same rule.
class LineReader {
 public:
  explicit LineReader(std::istream& in) : buffer_(in.rdbuf()) {}

  // The next line without its end; false at the end. A last line without one counts.
  bool next(std::string& line) {
    line.clear();
    if (!buffer_ || ended_) return false;
    if (lineNo_ == 0) detectEncoding();
    ++lineNo_;
    for (;;) {
      const int c = nextByte();
      if (c == kEnd) {
        ended_ = true;
        return !line.empty();
      }
      if (c == '\n') return true;
      if (c == '\r') {
        const int after = nextByte();
        if (after != '\n' && after != kEnd) lookahead_ = after;
        return true;
      }
      if (line.size() == maxLineBytes_ && jsonMayStart_ && opensObject(line))
        maxLineBytes_ = kMaxInputBytes;
      if (line.size() == maxLineBytes_)
        throw ParseError("line is longer than " + std::to_string(kMaxLineBytes) +
                             " bytes, the limit: '" + excerptLine(line) + "'",
                         lineNo_);
      line += static_cast<char>(c);
    }
  }

  std::size_t lineNo() const { return lineNo_; }

  // Lines of any length from here on, the input's own limit still holding: a JSON
  // document is held whole anyway, and many are written on one line.
  void unlimitLines() { maxLineBytes_ = kMaxInputBytes; }
  // Whether a line that opens a JSON object may pass the line limit (it then starts a
  // JSON document): only until the first text point line.
  void allowJsonStart(bool allowed) { jsonMayStart_ = allowed; }

 private:
  static constexpr int kEnd = std::char_traits<char>::eof();
  enum class Encoding { utf8, utf16le, utf16be };

  int rawByte() {
    const int c = buffer_->sbumpc();
    if (c != kEnd && ++bytes_ > kMaxInputBytes)
      throw ParseError(
          "input is larger than " + std::to_string(kMaxInputBytes >> 20) + " MiB, the limit",
          std::max<std::size_t>(lineNo_, 1));
    return c;
  }

  // Looks at the first two bytes for a UTF-16 byte order mark; anything else is kept to
  // be read as UTF-8 (a UTF-8 mark is dropped with the first line's other checks).
  void detectEncoding() {
    const int first = rawByte();
    if (first != 0xFF && first != 0xFE) {
      if (first != kEnd) pending_.push_back(static_cast<char>(first));
      return;
    }
    const int second = rawByte();
    if (first == 0xFF && second == 0xFE) {
      encoding_ = Encoding::utf16le;
    } else if (first == 0xFE && second == 0xFF) {
      encoding_ = Encoding::utf16be;
    } else {
      pending_.push_back(static_cast<char>(first));
      if (second != kEnd) pending_.push_back(static_cast<char>(second));
    }
  }

  int unit16() {
    const int a = rawByte();
    if (a == kEnd) return kEnd;
    const int b = rawByte();
    if (b == kEnd)
      throw ParseError("UTF-16 text ends in the middle of a character",
                       std::max<std::size_t>(lineNo_, 1));
    return encoding_ == Encoding::utf16le ? (a | b << 8) : (a << 8 | b);
  }

  // The next byte of the text as UTF-8.
  int nextByte() {
    if (lookahead_ != kEnd) {
      const int c = lookahead_;
      lookahead_ = kEnd;
      return c;
    }
    if (pendingAt_ < pending_.size()) return static_cast<unsigned char>(pending_[pendingAt_++]);
    pending_.clear();
    pendingAt_ = 0;
    if (encoding_ == Encoding::utf8) return rawByte();
    const int unit = unit16();
    if (unit == kEnd) return kEnd;
    std::uint32_t code = static_cast<std::uint32_t>(unit);
    if (unit >= 0xDC00 && unit <= 0xDFFF)
      throw ParseError("UTF-16 text has a lone low surrogate", lineNo_);
    if (unit >= 0xD800 && unit <= 0xDBFF) {
      const int low = unit16();
      if (low < 0xDC00 || low > 0xDFFF)
        throw ParseError("UTF-16 text has a lone high surrogate", lineNo_);
      code = 0x10000 + ((code - 0xD800) << 10) + (static_cast<std::uint32_t>(low) - 0xDC00);
    }
    appendUtf8(code);
    return static_cast<unsigned char>(pending_[pendingAt_++]);
  }

  void appendUtf8(std::uint32_t code) {
    auto put = [this](std::uint32_t byte) { pending_.push_back(static_cast<char>(byte)); };
    if (code < 0x80) {
      put(code);
    } else if (code < 0x800) {
      put(0xC0 | code >> 6), put(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      put(0xE0 | code >> 12), put(0x80 | (code >> 6 & 0x3F)), put(0x80 | (code & 0x3F));
    } else {
      put(0xF0 | code >> 18), put(0x80 | (code >> 12 & 0x3F)), put(0x80 | (code >> 6 & 0x3F));
      put(0x80 | (code & 0x3F));
    }
  }

  std::streambuf* buffer_;
  Encoding encoding_ = Encoding::utf8;
  std::string pending_;  // decoded bytes not yet returned
  std::size_t pendingAt_ = 0;
  int lookahead_ = kEnd;  // the byte read after a CR to see whether an LF follows
  bool ended_ = false;
  std::size_t lineNo_ = 0;
  std::uint64_t bytes_ = 0;
  std::uint64_t maxLineBytes_ = kMaxLineBytes;
  bool jsonMayStart_ = false;

  bool opensObject(const std::string& line) const {
    std::size_t at = lineNo_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    at = line.find_first_not_of(" \t", at);
    return at != std::string::npos && line[at] == '{';
  }
};

bool isControl(unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7F; }

// Strips, on the first line, a UTF-8 byte order mark, then refuses control bytes: strtod
// would stop at a NUL and read "1\0009" as 1.
void normaliseLine(std::string& line, std::size_t lineNo) {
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

bool allDigits(const std::string& text, std::size_t from, std::size_t to) {
  return from < to && std::all_of(text.begin() + static_cast<std::ptrdiff_t>(from),
                                  text.begin() + static_cast<std::ptrdiff_t>(to),
                                  [](char c) { return c >= '0' && c <= '9'; });
}

// The numbers docs/formats.md allows, as the app's parser reads them: an optional sign,
// decimal digits with an optional point, an optional exponent. strtod alone would also
// take hexadecimal ("0x1p3"). The spellings of infinity and NaN pass, so that validation
// refuses them naming the point.
bool isDecimal(const std::string& text) {
  std::size_t at = text.size() > 0 && (text[0] == '+' || text[0] == '-') ? 1 : 0;
  std::string word;
  for (std::size_t k = at; k < text.size(); ++k)
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(text[k])));
  if (word == "inf" || word == "infinity" || word == "nan") return true;
  const std::size_t exponent = text.find_first_of("eE", at);
  const std::size_t mantissaEnd = exponent == std::string::npos ? text.size() : exponent;
  if (exponent != std::string::npos) {
    std::size_t digits = exponent + 1;
    if (digits < text.size() && (text[digits] == '+' || text[digits] == '-')) ++digits;
    if (!allDigits(text, digits, text.size())) return false;
  }
  const std::size_t point = text.find('.', at);
  if (point == std::string::npos || point >= mantissaEnd) return allDigits(text, at, mantissaEnd);
  const bool before = point == at || allDigits(text, at, point);
  const bool after = point + 1 == mantissaEnd || allDigits(text, point + 1, mantissaEnd);
  return before && after && mantissaEnd - at > 1;
}

bool parseNumber(const std::string& text, double& value) {
  if (!isDecimal(text)) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  // Overflow to ±inf is kept (validation reports it); an empty or partial parse is not.
  return end != text.c_str() && end == text.c_str() + text.size();
}

// A point index in a truth file: decimal digits only, as the app reads them.
bool parseIndex(const std::string& text, std::uint32_t& value) {
  if (!allDigits(text, 0, text.size()) || text.size() > 10) return false;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (v > 4294967295ull) return false;
  value = static_cast<std::uint32_t>(v);
  return true;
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

// One `x y` line of the text format.
void readPointLine(ParsedPoints& out, const std::string& line, std::size_t lineNo) {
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
    throw ParseError("more than " + std::to_string(kMaxInputPoints) + " points, the limit", lineNo);
  out.points.push_back(p);
  out.lines.push_back(lineNo);
}

// The points of a JSON document: its top-level "points", an array of [x, y] (the app's
// curves and case files hold the drawing's points there); every other field is skipped
// unread. `text` holds the document's lines from `firstLine` on, each ended by '\n'; a
// point's line is where its '[' stands. Numbers follow the decimal rule of the text
// format. Errors are ParseErrors on the line where the scan stopped.
class JsonPoints {
 public:
  JsonPoints(const std::string& text, std::size_t firstLine)
      : text_(text),
        firstLine_(firstLine),
        lastLine_(firstLine + std::count(text.begin(), text.end(), '\n') - 1),
        line_(firstLine) {}

  ParsedPoints parse() {
    ParsedPoints out;
    bool found = false;
    space();
    expect('{', "a JSON object");
    space();
    if (peek() != '}') {
      for (;;) {
        space();
        const std::string key = string();
        space();
        expect(':', "':' after a key");
        space();
        if (key == "points") {
          if (found) fail("\"points\" is given twice");
          found = true;
          points(out);
        } else {
          skipValue(1);
        }
        space();
        if (peek() == ',') {
          ++at_;
          continue;
        }
        break;
      }
    }
    expect('}', "',' or '}' after a field");
    space();
    if (at_ != text_.size()) fail("text after the JSON object");
    if (!found)
      throw ParseError("a JSON point file needs \"points\": [[x, y], ...], as the app writes them",
                       firstLine_);
    return out;
  }

 private:
  static constexpr int kMaxDepth = 64;

  // A scan that ran off the end stands past the '\n' that ends the last line: the error
  // is on the last line.
  [[noreturn]] void fail(const std::string& message) const {
    throw ParseError(message, std::min(line_, lastLine_));
  }

  char peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }

  void space() {
    for (; at_ < text_.size(); ++at_) {
      const char c = text_[at_];
      if (c == '\n')
        ++line_;
      else if (c != ' ' && c != '\t' && c != '\r')
        return;
    }
  }

  void expect(char c, const char* what) {
    if (peek() != c) fail(std::string("expected ") + what + " in the JSON");
    ++at_;
  }

  // A string's text, escapes kept as written (only keys are compared, and only in ASCII).
  std::string string() {
    expect('"', "a string");
    std::string out;
    for (;;) {
      if (at_ >= text_.size()) fail("a JSON string does not end");
      const char c = text_[at_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("a control byte in a JSON string");
      out += c;
      if (c == '\\' && at_ < text_.size()) out += text_[at_++];
    }
  }

  std::string token() {
    const std::size_t from = at_;
    while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) ||
                                  text_[at_] == '-' || text_[at_] == '+' || text_[at_] == '.'))
      ++at_;
    return text_.substr(from, at_ - from);
  }

  double number(std::size_t point, const char* axis) {
    const std::string t = token();
    double v = 0;
    if (t.empty() || !parseNumber(t, v)) {
      const std::size_t end = std::min(text_.find_first_of(",]}\n", at_), at_ + 20);
      fail("points[" + std::to_string(point) + "]: " + axis + " is not a number: '" +
           excerptLine(t.empty() ? text_.substr(at_, end - at_) : t) + "'");
    }
    return v;
  }

  void points(ParsedPoints& out) {
    expect('[', "\"points\" to be an array of [x, y]");
    space();
    if (peek() == ']') {
      ++at_;
      return;
    }
    for (;;) {
      space();
      const std::size_t k = out.points.size();
      const std::size_t line = line_;
      if (peek() != '[') fail("points[" + std::to_string(k) + "] must be [x, y]");
      ++at_;
      space();
      Point p;
      p.x = number(k, "x");
      space();
      expect(',', "',' between x and y");
      space();
      p.y = number(k, "y");
      space();
      if (peek() != ']') fail("points[" + std::to_string(k) + "] must be [x, y], two numbers");
      ++at_;
      if (k == kMaxInputPoints)
        fail("more than " + std::to_string(kMaxInputPoints) + " points, the limit");
      out.points.push_back(p);
      out.lines.push_back(line);
      space();
      if (peek() == ',') {
        ++at_;
        continue;
      }
      expect(']', "',' or ']' in \"points\"");
      return;
    }
  }

  void skipValue(int depth) {
    if (depth > kMaxDepth) fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    const char c = peek();
    if (c == '"') {
      string();
    } else if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++at_;
      space();
      if (peek() == close) {
        ++at_;
        return;
      }
      for (;;) {
        space();
        if (c == '{') {
          string();
          space();
          expect(':', "':' after a key");
          space();
        }
        skipValue(depth + 1);
        space();
        if (peek() != ',') break;
        ++at_;
      }
      expect(close, c == '{' ? "',' or '}'" : "',' or ']'");
    } else if (token().empty()) {
      fail("expected a JSON value");
    }
  }

  const std::string& text_;
  std::size_t firstLine_;
  std::size_t lastLine_;
  std::size_t at_ = 0;
  std::size_t line_;
};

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
  // A first data line that opens a JSON object makes the input a JSON document: its
  // lines are gathered as they are and its "points" read at the end.
  std::string json;
  std::size_t jsonLine = 0;
  LineReader reader(in);
  reader.allowJsonStart(true);
  std::string text;
  while (reader.next(text)) {
    const std::size_t lineNo = reader.lineNo();
    if (jsonLine != 0) {
      json += text;
      json += '\n';
      continue;
    }
    if (skippable(text)) continue;
    normaliseLine(text, lineNo);
    if (skippable(text)) continue;  // a BOM alone
    if (out.points.empty() && text[text.find_first_not_of(" \t")] == '{') {
      jsonLine = lineNo;
      json = text + '\n';
      reader.unlimitLines();
      continue;
    }
    // Markup (an SVG, an HTML page) is named as such rather than misread as numbers.
    if (out.points.empty() && text[text.find_first_not_of(" \t")] == '<')
      throw ParseError(
          "this is SVG or other XML/HTML markup, not a point list: the command line reads `x "
          "y` lines or JSON (the app imports SVG)",
          lineNo);
    reader.allowJsonStart(false);
    readPointLine(out, text, lineNo);
  }
  return jsonLine != 0 ? JsonPoints(json, jsonLine).parse() : out;
}

std::vector<Edge> parseEdges(std::istream& in) {
  std::vector<Edge> out;
  forEachDataLine(in, [&](const std::string& line, std::size_t lineNo) {
    const auto f = fields(line);
    std::uint32_t i = 0, j = 0;
    if (f.size() != 2 || !parseIndex(f[0], i) || !parseIndex(f[1], j) || i == j) {
      throw ParseError("expected an edge `i j` of two different non-negative integers: '" +
                           excerptLine(line) + "'",
                       lineNo);
    }
    if (out.size() == kMaxInputEdges)
      throw ParseError("more than " + std::to_string(kMaxInputEdges) + " edges, the limit", lineNo);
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
