// Text point formats shared by the CLI and tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

// Limits on text input, so that a stream without newlines (/dev/zero) or a runaway file
// is refused instead of read into memory. A point line of two full-precision doubles is
// under 50 bytes; 256 MiB holds the core's 4,000,000-point cap at 64 bytes a line (the
// app's 32 MB file cap is stricter). Edges stop at 3 per point, the most a planar graph has.
constexpr std::size_t kMaxLineBytes = 4096;
constexpr std::uint64_t kMaxInputBytes = 256ull << 20;
constexpr std::size_t kMaxInputPoints = 4'000'000;
constexpr std::size_t kMaxInputEdges = 3 * kMaxInputPoints;

// A parse failure naming the 1-based line.
class ParseError : public Error {
 public:
  ParseError(const std::string& message, std::size_t line) : Error(message), line_(line) {}
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

struct ParsedPoints {
  std::vector<Point> points;
  std::vector<std::size_t> lines;  // 1-based source line of each point
};

// One point per line: `x y` in decimal (no hexadecimal), separated by whitespace or a
// comma. Blank lines and lines starting with '#' are skipped. The text is UTF-8 (a leading
// BOM is skipped) or UTF-16 of either byte order when it starts with that BOM; LF, CRLF
// and a lone CR end lines, and the last line needs no newline (docs/formats.md).
// Non-finite values are parsed (validation reports them with their index). Control bytes
// (NUL, ESC, ...) in a point line, a line longer than kMaxLineBytes, more than
// kMaxInputBytes or kMaxInputPoints are a ParseError; messages quote the line only as
// excerptLine() does.
ParsedPoints parsePoints(std::istream& in);

// Ground-truth edges, one `i j` pair of decimal digits per line (0-based), '#' comments
// allowed; the same text rules and limits, with kMaxInputEdges.
std::vector<Edge> parseEdges(std::istream& in);

// At most about 60 characters of `line` for a message: bytes outside printable ASCII as
// \xNN, a backslash as \\, and "..." when cut, so nothing reaches a terminal raw.
std::string excerptLine(const std::string& line);

// A file that cannot be opened, read or parsed; the message names it, as `path: is a
// directory`, `path: cannot open file: REASON` or `name:line: message`.
class FileError : public Error {
 public:
  using Error::Error;
};

// A failed write (a full disk, /dev/full): the message is `write error: NAME: REASON`.
class WriteError : public Error {
 public:
  using Error::Error;
};

// parsePoints on a stream called `name` in errors (e.g. "<stdin>").
ParsedPoints parsePointsNamed(std::istream& in, const std::string& name);
// parsePoints and parseEdges on a file. Throw FileError; a directory is refused, not read
// as an empty file.
ParsedPoints loadPoints(const std::string& path);
std::vector<Edge> loadEdges(const std::string& path);

}  // namespace recurve
