// Text point formats shared by the CLI and tests.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include "recurve/types.hpp"

namespace recurve {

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

// One point per line: `x y`, separated by whitespace or a comma. Blank lines and lines
// starting with '#' are skipped; a leading UTF-8 BOM and CR line endings are accepted.
// Non-finite values are parsed (validation reports them with their index).
ParsedPoints parsePoints(std::istream& in);

// Ground-truth edges, one `i j` pair per line (0-based), '#' comments allowed.
std::vector<Edge> parseEdges(std::istream& in);

// A file that cannot be opened or parsed; the message names it, as `path: cannot open
// file` or `name:line: message`.
class FileError : public Error {
 public:
  using Error::Error;
};

// parsePoints on a stream called `name` in errors (e.g. "<stdin>").
ParsedPoints parsePointsNamed(std::istream& in, const std::string& name);
// parsePoints and parseEdges on a file. Throw FileError.
ParsedPoints loadPoints(const std::string& path);
std::vector<Edge> loadEdges(const std::string& path);

}  // namespace recurve
