// What the subcommands share: writing standard output with its errors caught, and the
// command line's limit on otr.
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "recurve/point_io.hpp"
#include "recurve/types.hpp"

namespace recurve::cli {

void checkOtrSize(const std::string& algorithm, std::size_t points, const std::string& what) {
  if (algorithm != "otr" || points <= kOtrMaxPoints) return;
  throw Error(what + ": " + std::to_string(points) + " points, more than the " +
              std::to_string(kOtrMaxPoints) +
              " otr takes on the command line (it would run for minutes); use auto, sigdt or "
              "crust");
}

void checkStdout() {
  if (std::cout) {
    errno = 0;
    std::cout.flush();
  }
  if (!std::cout)
    throw WriteError(std::string("write error: standard output: ") +
                     (errno ? std::strerror(errno) : "input/output error"));
}

void emit(const std::string& text) {
  errno = 0;
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  checkStdout();
}

}  // namespace recurve::cli
