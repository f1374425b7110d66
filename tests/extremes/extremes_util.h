#pragma once
// Helpers for the extremes tests: small scenes and a check that nothing non-finite escapes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/mass_def.h"
#include "engine/model.h"
#include "tests/engine/test_util.h"

namespace msd::test {

// The engine tests' helpers (tests/engine/test_util.h), with the argument order these tests
// read best in.
inline MassDef MassAt(std::vector<double> x, double m = 1, bool mobile = true,
                      std::string name = {}) {
  return Mass(m, mobile, std::move(x), std::move(name));
}

inline LinkDef LinkOf(int a, int b, double k, double d = 0, double rest = -1,
                      std::string name = {}) {
  LinkDef def = Link(a, b, k, d, LinkKind::kPlain, {}, std::move(name));
  return rest >= 0 ? WithRest(def, rest) : def;
}

template <typename S>
bool AllFinite(const Model<S>& m) {
  for (S x : m.Masses().Positions())
    if (!std::isfinite(x)) return false;
  for (S f : m.Masses().Forces())
    if (!std::isfinite(f)) return false;
  return true;
}

// Steps `ticks` times; fails on the first tick that leaves a non-finite position or force or
// a position beyond the guard's limit.
template <typename S>
void StepFinite(Model<S>& m, int ticks, double limit = 1e9) {
  for (int t = 0; t < ticks; ++t) {
    m.Step();
    ASSERT_TRUE(AllFinite(m)) << "tick " << t;
    for (S x : m.Masses().Positions()) ASSERT_LE(std::abs(double(x)), limit) << "tick " << t;
  }
}

}  // namespace msd::test
