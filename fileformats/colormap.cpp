#include "fileformats/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace msd::render {

namespace {

// magma at t = 0, 1/8, ..., 1.
constexpr std::array<Rgb, 9> kAnchors = {{{0, 0, 4},
                                          {28, 16, 68},
                                          {79, 18, 123},
                                          {129, 37, 129},
                                          {181, 54, 122},
                                          {229, 80, 100},
                                          {251, 135, 97},
                                          {254, 194, 135},
                                          {252, 253, 191}}};

// RdBu reversed at t = -1, -0.5, 0, 0.5, 1.
constexpr std::array<Rgb, 5> kDiverging = {
    {{5, 48, 97}, {67, 147, 195}, {247, 247, 247}, {214, 96, 77}, {103, 0, 31}}};

std::uint8_t Mix(std::uint8_t a, std::uint8_t b, float u) {
  return static_cast<std::uint8_t>(std::lround(a + (b - a) * u));
}

}  // namespace

Rgb MagmaColour(float t) {
  if (!(t > 0.0f)) return kAnchors.front();  // also NaN
  if (t >= 1.0f) return kAnchors.back();
  const float position = t * (kAnchors.size() - 1);
  const int i = std::min(static_cast<int>(position), static_cast<int>(kAnchors.size()) - 2);
  const float u = position - i;
  const Rgb& a = kAnchors[i];
  const Rgb& b = kAnchors[i + 1];
  return {Mix(a.r, b.r, u), Mix(a.g, b.g, u), Mix(a.b, b.b, u)};
}

Rgb DivergingColour(float t) {
  if (std::isnan(t)) return kDiverging[2];
  if (!(t > -1.0f)) return kDiverging.front();
  if (t >= 1.0f) return kDiverging.back();
  const float position = (t + 1.0f) * 0.5f * (kDiverging.size() - 1);
  const int i = std::min(static_cast<int>(position), static_cast<int>(kDiverging.size()) - 2);
  const float u = position - i;
  const Rgb& a = kDiverging[i];
  const Rgb& b = kDiverging[i + 1];
  return {Mix(a.r, b.r, u), Mix(a.g, b.g, u), Mix(a.b, b.b, u)};
}

}  // namespace msd::render
