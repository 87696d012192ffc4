// What tests parameterised over the registry share: the ids, a GoogleTest name for each
// (ids may contain '-', which test names may not), and which results may change with
// the input order.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "recurve/reconstruct.hpp"

namespace recurve::test {

inline std::vector<std::string> registeredIds() {
  std::vector<std::string> ids;
  for (const AlgorithmInfo& a : algorithms()) ids.push_back(a.id);
  return ids;
}

inline std::string testNameOf(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

}  // namespace recurve::test
