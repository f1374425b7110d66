// The speed-against-accuracy sweep behind `msdsynth accuracy` (issue 6, docs/accuracy.md).
//
// For each integrator x precision x substep count it measures, on the engine itself:
// - a bank of independent oscillators (one per K/M and damping ratio, each a mass on a plain
//   link to one fixed anchor): frequency (cents against eq. 3.16's ωd = sqrt(K/M - (D/2M)²),
//   Te = 1) and decay time (% against 1/α, α = D/2M), fitted by FitOscillation (fit.h);
// - the same bank undamped over many ticks: the drift of the scheme's conserved energy;
// - a non-uniform, tensioned 2-D chain: its modal frequencies against the eigenvalues of the
//   linearised system (modal.h);
// - a 1000-mass 2-D chain: the cost in ns per element (mass or link) per tick.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "engine/model.h"

namespace msd::analysis {

struct SweepOptions {
  std::vector<IntegratorKind> integrators = {IntegratorKind::kMsd, IntegratorKind::kCentredDamping,
                                             IntegratorKind::kSymplecticEuler,
                                             IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4};
  std::vector<int> substeps = {1, 2, 4, 8};
  std::vector<double> ratios = {1e-4, 1e-3, 1e-2, 0.1, 0.5, 1, 2, 3, 3.9};  // K/M per tick²
  std::vector<double> zetas = {0, 0.01, 0.1};  // of critical: D = 2ζ sqrt(KM)
  std::int64_t fitTicks = 1 << 15;             // oscillator and modal records
  std::int64_t energyTicks = 1000000;          // undamped drift
  int chainMasses = 1000;                      // cost
  int costRepeats = 7;                         // medians of these
  double costSecondsPerRepeat = 0.004;
  static SweepOptions Quick();  // a few thousand ticks, two integrators: for tests
};

struct OscillatorResult {
  double kOverM = 0, zeta = 0, dOverM = 0;
  bool stable = false;
  double omegaExpected = 0, omegaMeasured = 0, cents = 0;     // radians per tick
  double tauExpected = 0, tauMeasured = 0, decayPercent = 0;  // ticks; NaN when ζ = 0
};

struct EnergyResult {
  double kOverM = 0;
  bool stable = false;
  double drift = 0;   // max |E - E0| / E0 of the scheme's invariant (EnergyInvariantName)
  double wobble = 0;  // the same for the physical energy ½ M v² + ½ K x²
};

struct ConfigResult {
  IntegratorKind kind = IntegratorKind::kMsd;
  bool isFloat = false;
  int substeps = 1;
  std::vector<OscillatorResult> oscillators;
  std::vector<EnergyResult> energy;
  bool modalStable = false;
  double modalMaxCents = 0, modalRmsCents = 0;  // over the chain's modes
  double nsPerElement = 0;                      // per mass or link per tick, substeps included
};

// What energy the drift column measures for `kind`, and why it is conserved.
const char* EnergyInvariantName(IntegratorKind kind);

// The scheme's invariant for a unit mass at x with speed v (per tick), K/M = k.
double EnergyInvariant(IntegratorKind kind, int substeps, double k, double x, double v);

// A mass M = 1 on a plain link to a fixed anchor at -1 (rest length 1), one per (K, D) pair,
// each starting at rest at x = amplitude; oscillator i is mass i + 1, its link is link i.
template <typename S>
Model<S> OscillatorBank(IntegratorKind kind, int substeps,
                        const std::vector<std::pair<double, double>>& kd, double amplitude);

// The modal test chain: `mobile` masses of unequal M between two fixed ends along x, links of
// unequal K and length under one tension, scaled so the highest ω² is `topOmega2`.
template <typename S>
Model<S> ModalChain(IntegratorKind kind, int substeps, int mobile, double topOmega2);

// A uniform 2-D chain of `masses` (ends fixed), stretched, with a small transverse shape.
template <typename S>
Model<S> CostChain(IntegratorKind kind, int substeps, int masses);

using Progress = std::function<void(const std::string&)>;
std::vector<ConfigResult> RunSweep(const SweepOptions& options, const Progress& progress = {});
void WriteSweepCsv(std::FILE* f, const std::vector<ConfigResult>& results);

// Pre-warping: the report's scheme tuned with K = M ω² against tuning::StiffnessForFrequency,
// undamped and with tuning::DampingForDecayTime, measured. One CSV row per target.
void WritePrewarpCsv(std::FILE* f, std::int64_t ticks);

// Float against double: the modal chain run in both from the same start; the rms position
// difference relative to the rms displacement at each power of ten of ticks up to `ticks`.
void WriteDivergenceCsv(std::FILE* f, std::int64_t ticks);

}  // namespace msd::analysis
