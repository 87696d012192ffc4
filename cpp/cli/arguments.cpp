#include "arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>

#include "recurve/types.hpp"

namespace recurve::cli {

bool parseArguments(const Command& command, int argc, char** argv, int first) {
  std::size_t positional = 0;
  std::set<std::string> seen;
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return false;
    const bool bareDashes = arg == "--" && command.anyOption;
    if (arg.rfind("--", 0) == 0 && !bareDashes) {
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw UsageError(arg + " needs a value");
        return argv[++i];
      };
      if (arg.size() > 2 && !seen.insert(arg).second)
        throw Error(command.name + " option " + arg + " given twice; give each option once");
      bool known = false;
      for (const auto& [name, set] : command.flags) {
        if (name != arg) continue;
        set();
        known = true;
        break;
      }
      for (const auto& [name, set] : command.options) {
        if (known || name != arg) continue;
        set(value());
        known = true;
        break;
      }
      if (known) continue;
      if (!command.anyOption || arg.size() <= 2)
        throw UsageError("unknown " + command.name + " option '" + arg + "'");
      const std::string name = arg.substr(2);
      command.anyOption(name, value());
    } else if (positional < command.positional.size()) {
      *command.positional[positional++] = arg;
    } else {
      throw UsageError("unexpected argument '" + arg + "'");
    }
  }
  return true;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

bool toNumber(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && !*end;
}

std::size_t parseCount(const std::string& option, const std::string& text) {
  // Through strtod so that 1e6 reads as a million; below 2^53 every integer is exact.
  double value = 0;
  if (!toNumber(text, value) || !(value >= 0 && value < 0x1p53 && value == std::floor(value)))
    throw Error(option + " needs non-negative integers, got '" + text + "'");
  return static_cast<std::size_t>(value);
}

int parsePositive(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end || errno == ERANGE || value < 1 ||
      value > std::numeric_limits<int>::max())
    throw Error(option + " needs a positive integer, got '" + text + "'");
  return static_cast<int>(value);
}

std::uint64_t parseUnsigned64(const std::string& option, const std::string& text) {
  // strtoull alone would take " 7", "+7" and "-7" (as 2^64 - 7) and saturate on overflow.
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  errno = 0;
  const unsigned long long value = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  const std::string message = option + " needs an integer from 0 to " +
                              std::to_string(std::numeric_limits<std::uint64_t>::max()) +
                              ", got '" + text + "'";
  if (!digits) throw UsageError(message);
  if (errno == ERANGE) throw Error(message);
  return value;
}

}  // namespace recurve::cli
