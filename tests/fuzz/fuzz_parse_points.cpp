// libFuzzer target: the text point and edge parsers accept any bytes and either parse
// or throw ParseError naming a line within the input, with a bounded excerpt free of
// control bytes; the dataset index parser parses or throws Error, whatever the nesting.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "recurve/dataset.hpp"
#include "recurve/point_io.hpp"

namespace {

// A message quotes at most a short excerpt of the input, and never a raw control byte.
void checkMessage(const char* message) {
  const std::string text(message);
  if (text.size() > 300) std::abort();
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Lines end at LF, CRLF or a lone CR (docs/formats.md); counted over the raw bytes, this
  // is an upper bound for UTF-16 text too.
  std::size_t lines = 1;
  for (std::size_t i = 0; i < text.size(); ++i)
    lines += text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'));
  try {
    std::istringstream in(text);
    const auto parsed = recurve::parsePoints(in);
    if (parsed.points.size() != parsed.lines.size()) std::abort();
    for (std::size_t line : parsed.lines) {
      if (line < 1 || line > lines) std::abort();
    }
  } catch (const recurve::ParseError& e) {
    if (e.line() < 1 || e.line() > lines) std::abort();
    checkMessage(e.what());
  }
  try {
    std::istringstream in(text);
    for (const auto& [a, b] : recurve::parseEdges(in)) {
      if (a >= b) std::abort();
    }
  } catch (const recurve::ParseError& e) {
    if (e.line() < 1 || e.line() > lines) std::abort();
    checkMessage(e.what());
  }
  try {
    std::istringstream in(text);
    recurve::parseDatasetIndex(in);
  } catch (const recurve::Error&) {
  }
  return 0;
}
