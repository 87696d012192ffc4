// What the subcommands share: writing standard output with its errors caught, and the
// command line's point limits (from the registry).
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "recurve/point_io.hpp"
#include "recurve/reconstruct.hpp"
#include "recurve/types.hpp"

namespace recurve::cli {

namespace {

const AlgorithmInfo* infoOf(const std::string& algorithm) {
  for (const AlgorithmInfo& a : algorithms())
    if (a.id == algorithm) return &a;
  return nullptr;
}

}  // namespace

std::size_t pointLimitOf(const std::string& algorithm) {
  const AlgorithmInfo* info = infoOf(algorithm);
  return info ? info->pointLimit.points : 0;
}

void checkPointLimit(const std::string& algorithm, std::size_t points, const std::string& what) {
  const AlgorithmInfo* info = infoOf(algorithm);
  if (!info || info->pointLimit.points == 0 || points <= info->pointLimit.points) return;
  throw Error(what + ": " + std::to_string(points) + " points, more than the " +
              std::to_string(info->pointLimit.points) + " " + algorithm +
              " takes on the command line (it would run for minutes); use " +
              info->pointLimit.instead);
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
