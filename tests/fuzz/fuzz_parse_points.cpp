// libFuzzer target: the text point and edge parsers accept any bytes and either parse
// or throw ParseError naming a line within the input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "recurve/point_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n';
  try {
    std::istringstream in(text);
    const auto parsed = recurve::parsePoints(in);
    if (parsed.points.size() != parsed.lines.size()) std::abort();
    for (std::size_t line : parsed.lines) {
      if (line < 1 || line > lines) std::abort();
    }
  } catch (const recurve::ParseError& e) {
    if (e.line() < 1 || e.line() > lines) std::abort();
  }
  try {
    std::istringstream in(text);
    for (const auto& [a, b] : recurve::parseEdges(in)) {
      if (a >= b) std::abort();
    }
  } catch (const recurve::ParseError& e) {
    if (e.line() < 1 || e.line() > lines) std::abort();
  }
  return 0;
}
