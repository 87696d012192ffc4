#include "io/json.hpp"

#include <cstdio>

namespace recurve::json {

std::string quote(std::string_view text) {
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

void writeString(std::ostream& out, std::string_view text) { out << quote(text); }

ObjectWriter::ObjectWriter(std::ostream& out, Spacing spacing) : out_(out), spacing_(spacing) {
  out_ << '{';
}

ObjectWriter& ObjectWriter::field(std::string_view name, std::string_view text) {
  writeString(key(name), text);
  return *this;
}

ObjectWriter& ObjectWriter::field(std::string_view name, bool value) {
  key(name) << (value ? "true" : "false");
  return *this;
}

std::ostream& ObjectWriter::key(std::string_view name) {
  const bool spaced = spacing_ == Spacing::spaced;
  if (!first_) out_ << (spaced ? ", " : ",");
  first_ = false;
  writeString(out_, name);
  return out_ << (spaced ? ": " : ":");
}

void ObjectWriter::close() { out_ << '}'; }

ArrayWriter::ArrayWriter(std::ostream& out, Layout layout) : out_(out), layout_(layout) {
  out_ << '[';
}

ArrayWriter& ArrayWriter::value(std::string_view text) {
  writeString(item(), text);
  return *this;
}

std::ostream& ArrayWriter::item() {
  if (layout_ == Layout::onePerLine)
    out_ << (first_ ? "\n" : ",\n");
  else if (!first_)
    out_ << ',';
  first_ = false;
  return out_;
}

void ArrayWriter::close() { out_ << (layout_ == Layout::onePerLine ? "\n]" : "]"); }

}  // namespace recurve::json
