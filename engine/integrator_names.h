// The integrators' names, as scene files and `simulate --integrator` spell them, and their
// labels for people (the window's menu): the one table of both.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "engine/defs.h"

namespace msd {

inline constexpr std::array<std::pair<std::string_view, IntegratorKind>, 5> kIntegratorNames{{
    {"msd", IntegratorKind::kMsd},
    {"centred", IntegratorKind::kCentredDamping},
    {"symplectic-euler", IntegratorKind::kSymplecticEuler},
    {"verlet", IntegratorKind::kVelocityVerlet},
    {"rk4", IntegratorKind::kRk4},
}};
// In the order of kIntegratorNames (and of IntegratorKind).
inline constexpr std::array<const char*, 5> kIntegratorLabels{
    "msd (eq. 4.5)", "centred damping", "symplectic Euler", "velocity Verlet", "RK4"};

inline const char* IntegratorLabel(IntegratorKind kind) {
  for (std::size_t i = 0; i < kIntegratorNames.size(); ++i)
    if (kIntegratorNames[i].second == kind) return kIntegratorLabels[i];
  return "?";
}

inline const char* IntegratorName(IntegratorKind kind) {
  for (const auto& [name, k] : kIntegratorNames)
    if (k == kind) return name.data();
  return "?";
}

inline std::optional<IntegratorKind> ParseIntegrator(std::string_view name) {
  for (const auto& [n, k] : kIntegratorNames)
    if (n == name) return k;
  return std::nullopt;
}

}  // namespace msd
