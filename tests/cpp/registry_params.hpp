// What tests parameterised over the registry share: the ids, each one's descriptor, and a
// GoogleTest name for each (ids may contain '-', which test names may not).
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

// The registry's descriptor of `id`; fails the test for an id it does not list.
inline const AlgorithmInfo& infoOf(const std::string& id) {
  for (const AlgorithmInfo& a : algorithms())
    if (a.id == id) return a;
  ADD_FAILURE() << "the registry lists no algorithm " << id;
  static const AlgorithmInfo none{};
  return none;
}

inline std::string testNameOf(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

}  // namespace recurve::test
