#pragma once
// Helpers for the extremes tests: small scenes and a check that nothing non-finite escapes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/model.h"

namespace msd::test {

inline MassDef MassAt(std::vector<double> x, double m = 1, bool mobile = true,
                      std::string name = {}) {
  MassDef def;
  def.name = std::move(name);
  def.mass = m;
  def.mobile = mobile;
  def.position = std::move(x);
  return def;
}

inline LinkDef LinkOf(int a, int b, double k, double d = 0, double rest = -1,
                      std::string name = {}) {
  LinkDef def;
  def.name = std::move(name);
  def.mass1 = a;
  def.mass2 = b;
  def.stiffness = k;
  def.damping = d;
  if (rest >= 0) {
    def.hasRestLength = true;
    def.restLength = rest;
  }
  return def;
}

template <typename S>
bool AllFinite(const Model<S>& m) {
  for (S x : m.Positions())
    if (!std::isfinite(x)) return false;
  for (S f : m.Forces())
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
    for (S x : m.Positions()) ASSERT_LE(std::abs(double(x)), limit) << "tick " << t;
  }
}

}  // namespace msd::test
