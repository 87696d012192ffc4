// The one JSON writer: string escaping, objects written field by field and arrays item by
// item, so no caller hand-writes quotes or separators. Numbers go through the stream as `out <<
// value`, so the stream's precision and flags decide their digits.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>

namespace recurve::json {

// `text` as a JSON string literal: quotes, backslashes and control characters escaped.
std::string quote(std::string_view text);
void writeString(std::ostream& out, std::string_view text);

// One object, `{` on construction and `}` on close(). Compact gives `{"a":1,"b":2}`,
// spaced gives `{"a": 1, "b": 2}`.
class ObjectWriter {
 public:
  enum class Spacing { compact, spaced };

  explicit ObjectWriter(std::ostream& out, Spacing spacing = Spacing::compact);

  ObjectWriter& field(std::string_view name, std::string_view text);
  ObjectWriter& field(std::string_view name, const std::string& text) {
    return field(name, std::string_view(text));
  }
  ObjectWriter& field(std::string_view name, const char* text) {
    return field(name, std::string_view(text));
  }
  ObjectWriter& field(std::string_view name, bool value);
  template <
      class Number,
      std::enable_if_t<std::is_arithmetic_v<Number> && !std::is_same_v<Number, bool>, int> = 0>
  ObjectWriter& field(std::string_view name, Number value) {
    key(name) << value;
    return *this;
  }
  // Writes the separator and `"name":`; the caller then writes the value itself (an
  // array, a nested object, preformatted text).
  std::ostream& key(std::string_view name);
  void close();

 private:
  std::ostream& out_;
  Spacing spacing_;
  bool first_ = true;
};

// One array, `[` on construction and `]` on close(). Compact gives `[1,2]`; one per line
// gives `[\n1,\n2\n]`, for arrays of records that a person reads or diffs line by line.
class ArrayWriter {
 public:
  enum class Layout { compact, onePerLine };

  explicit ArrayWriter(std::ostream& out, Layout layout = Layout::compact);

  ArrayWriter& value(std::string_view text);
  ArrayWriter& value(const std::string& text) { return value(std::string_view(text)); }
  ArrayWriter& value(const char* text) { return value(std::string_view(text)); }
  template <
      class Number,
      std::enable_if_t<std::is_arithmetic_v<Number> && !std::is_same_v<Number, bool>, int> = 0>
  ArrayWriter& value(Number number) {
    item() << number;
    return *this;
  }
  // Writes the separator; the caller then writes the item itself (an array, an object).
  std::ostream& item();
  void close();

 private:
  std::ostream& out_;
  Layout layout_;
  bool first_ = true;
};

// `values` (numbers or strings) as one compact array.
template <class Values>
void writeArray(std::ostream& out, const Values& values) {
  ArrayWriter array(out);
  for (const auto& v : values) array.value(v);
  array.close();
}

}  // namespace recurve::json
