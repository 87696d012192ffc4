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

// The alpha shape may change with the input order: CGAL's Alpha_shape_2 depends on the
// order it gets the points in. Given them in lexicographic order, its native and wasm
// builds disagreed on nearly collinear samples (ill-conditioned circumradii), and exact
// alpha comparison, which mends that, costs 38 KB of the gzipped wasm budget. OTR gets its
// points in lexicographic order and is covered.
inline bool dependsOnInputOrder(const std::string& id) { return id == "alpha"; }

}  // namespace recurve::test
