#include "engine/analysis/accuracy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/analysis/fit.h"
#include "engine/analysis/limits.h"
#include "engine/analysis/modal.h"
#include "engine/mass_def.h"
#include "engine/tuning.h"

namespace msd::analysis {

namespace {

// Small enough that a mass never reaches its anchor at -1, even when the report's scheme near
// K/M + 2D/M = 4 swings to 1/cos(θ/2) times its start (14 times at K/M = 3.9, ζ = 0.01).
constexpr double kAmplitude = 0.01;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

double Cents(double measured, double expected) {
  return 1200.0 * std::log2(measured / expected);
}

// Floors below which a record is rounding noise: the link length ~1 is rounded to its ulp.
template <typename S>
double NoiseFloor() {
  return sizeof(S) == sizeof(float) ? 1e-4 : 1e-10;
}
template <typename S>
double GrowthTolerance() {
  return sizeof(S) == sizeof(float) ? 1e-5 : 1e-8;
}

template <typename S>
LinkDef PlainLink(int a, int b, double k, double d, double rest) {
  LinkDef def;
  def.mass1 = a;
  def.mass2 = b;
  def.stiffness = k;
  def.damping = d;
  def.hasRestLength = true;
  def.restLength = rest;
  return def;
}

// Records x of every oscillator of the bank, one vector per oscillator.
template <typename S>
std::vector<std::vector<double>> RecordBank(Model<S>& model, int count, std::int64_t ticks) {
  std::vector<std::vector<double>> x(count, std::vector<double>(ticks));
  for (std::int64_t t = 0; t < ticks; ++t) {
    for (int i = 0; i < count; ++i) x[i][t] = model.Masses().Position(i + 1, 0);
    model.Step();
  }
  return x;
}

// Beyond 1000 times its start, or halfway to the bank's anchor at -1 (past it the link's
// length |x + 1| folds and the oscillator is no longer linear).
bool Diverged(const std::vector<double>& x, double amplitude) {
  const double bound = std::min(1e3 * amplitude, 0.5);
  for (double v : x)
    if (!std::isfinite(v) || std::abs(v) > bound) return true;
  return false;
}

template <typename S>
std::vector<OscillatorResult> MeasureOscillators(const SweepOptions& o, IntegratorKind kind,
                                                 int substeps) {
  std::vector<OscillatorResult> out;
  std::vector<std::pair<double, double>> kd;
  for (double k : o.ratios)
    for (double z : o.zetas) {
      OscillatorResult r;
      r.kOverM = k;
      r.zeta = z;
      r.dOverM = tuning::DampingForRatio(z, k, 1.0);
      kd.emplace_back(k, r.dOverM);
      out.push_back(r);
    }
  Model<S> model = OscillatorBank<S>(kind, substeps, kd, kAmplitude);
  const auto x = RecordBank(model, static_cast<int>(kd.size()), o.fitTicks);
  for (size_t i = 0; i < out.size(); ++i) {
    OscillatorResult& r = out[i];
    const double alpha = r.dOverM / 2;                      // eq. 3.15, Te = 1
    r.omegaExpected = std::sqrt(r.kOverM - alpha * alpha);  // eq. 3.16
    r.tauExpected = alpha > 0 ? 1 / alpha : kNaN;
    if (Diverged(x[i], kAmplitude)) continue;  // or it reached its anchor
    const size_t n = UsefulLength(x[i], NoiseFloor<S>() * kAmplitude);
    const OscillationFit fit = FitOscillation(std::span<const double>(x[i].data(), n));
    if (!fit.oscillates || fit.radius > 1 + GrowthTolerance<S>()) continue;
    r.stable = true;
    r.omegaMeasured = fit.omega;
    r.cents = Cents(fit.omega, r.omegaExpected);
    if (alpha > 0) {
      r.tauMeasured = -1 / std::log(fit.radius);
      r.decayPercent = 100 * (r.tauMeasured / r.tauExpected - 1);
    } else {
      r.tauMeasured = r.decayPercent = kNaN;
    }
  }
  return out;
}

template <typename S>
std::vector<EnergyResult> MeasureEnergy(const SweepOptions& o, IntegratorKind kind, int substeps) {
  std::vector<std::pair<double, double>> kd;
  std::vector<EnergyResult> out;
  for (double k : o.ratios) {
    kd.emplace_back(k, 0.0);
    EnergyResult e;
    e.kOverM = k;
    out.push_back(e);
  }
  Model<S> model = OscillatorBank<S>(kind, substeps, kd, kAmplitude);
  const int n = static_cast<int>(kd.size());
  std::vector<double> e0(n), p0(n), drift(n, 0), wobble(n, 0);
  std::vector<bool> bad(n, false);
  for (std::int64_t t = 0; t <= o.energyTicks; ++t) {
    for (int i = 0; i < n; ++i) {
      const double x = model.Masses().Position(i + 1, 0), v = model.Masses().Speed(i + 1, 0);
      const double k = kd[i].first;
      const double inv = EnergyInvariant(kind, substeps, k, x, v);
      const double phys = 0.5 * v * v + 0.5 * k * x * x;
      if (t == 0) {
        e0[i] = inv;
        p0[i] = phys;
        continue;
      }
      if (!std::isfinite(inv) || std::abs(x) > 1e3 * kAmplitude) bad[i] = true;
      drift[i] = std::max(drift[i], std::abs(inv - e0[i]) / e0[i]);
      wobble[i] = std::max(wobble[i], std::abs(phys - p0[i]) / p0[i]);
    }
    if (t < o.energyTicks) model.Step();
  }
  for (int i = 0; i < n; ++i) {
    // Growth shows as drift: a bounded scheme's invariant stays within rounding.
    out[i].stable = !bad[i] && drift[i] <= 1;
    out[i].drift = drift[i];
    out[i].wobble = wobble[i];
  }
  return out;
}

template <typename S>
void MeasureModes(const SweepOptions& o, IntegratorKind kind, int substeps, ConfigResult& r) {
  Model<S> model = ModalChain<S>(kind, substeps, 8, 1.0);
  const Modes modes = LinearisedModes(model);
  const Eigen::Index n = modes.omega2.size();
  std::vector<double> eq(n);
  for (Eigen::Index i = 0; i < n; ++i)
    eq[i] = model.Masses().Position(modes.dofMass[i], modes.dofAxis[i]);
  // Excite every mode by the same small amplitude. The geometric nonlinearity of a 2-D link
  // couples the modes at first order in amplitude / length, which biases the fit; float
  // needs the larger amplitude to stay above its rounding (ulp ~5e-7 at |x| ~ 5).
  const double amplitude = sizeof(S) == sizeof(float) ? 1e-3 : 1e-5;
  const Eigen::VectorXd start = modes.shapes * Eigen::VectorXd::Constant(n, amplitude);
  for (Eigen::Index i = 0; i < n; ++i)
    model.SetPosition(modes.dofMass[i], modes.dofAxis[i], static_cast<S>(eq[i] + start(i)));
  const Eigen::MatrixXd project = modes.shapes.transpose() * modes.mass.asDiagonal();
  std::vector<std::vector<double>> q(n, std::vector<double>(o.fitTicks));
  Eigen::VectorXd dx(n);
  for (std::int64_t t = 0; t < o.fitTicks; ++t) {
    for (Eigen::Index i = 0; i < n; ++i)
      dx(i) = double(model.Masses().Position(modes.dofMass[i], modes.dofAxis[i])) - eq[i];
    const Eigen::VectorXd qt = project * dx;
    for (Eigen::Index k = 0; k < n; ++k) q[k][t] = qt(k);
    model.Step();
  }
  r.modalStable = model.GuardEvents() == 0;
  double maxCents = 0, sumSq = 0;
  for (Eigen::Index k = 0; k < n && r.modalStable; ++k) {
    if (Diverged(q[k], amplitude)) {
      r.modalStable = false;
      break;
    }
    const OscillationFit fit = FitOscillation(q[k]);
    if (!fit.oscillates || fit.radius > 1 + 1e-3) {  // the coupling makes r wobble ~1e-5
      r.modalStable = false;
      break;
    }
    const double c = Cents(fit.omega, std::sqrt(modes.omega2(k)));
    maxCents = std::max(maxCents, std::abs(c));
    sumSq += c * c;
  }
  r.modalMaxCents = maxCents;
  r.modalRmsCents = std::sqrt(sumSq / static_cast<double>(n));
}

template <typename S>
double MeasureCost(const SweepOptions& o, IntegratorKind kind, int substeps) {
  using Clock = std::chrono::steady_clock;
  Model<S> model = CostChain<S>(kind, substeps, o.chainMasses);
  const double elements = model.MassCount() + model.LinkCount();
  model.Run(32);
  std::uint64_t ticks = 8;
  for (;;) {  // calibrate: one repeat lasts at least costSecondsPerRepeat
    const auto t0 = Clock::now();
    model.Run(ticks);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s >= o.costSecondsPerRepeat || ticks > (1u << 24)) break;
    ticks *= 2;
  }
  std::vector<double> ns;
  for (int r = 0; r < o.costRepeats; ++r) {
    const auto t0 = Clock::now();
    model.Run(ticks);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    ns.push_back(s * 1e9 / (static_cast<double>(ticks) * elements));
  }
  std::nth_element(ns.begin(), ns.begin() + ns.size() / 2, ns.end());
  return ns[ns.size() / 2];
}

template <typename S>
ConfigResult RunConfig(const SweepOptions& o, IntegratorKind kind, int substeps) {
  ConfigResult r;
  r.kind = kind;
  r.isFloat = sizeof(S) == sizeof(float);
  r.substeps = substeps;
  r.oscillators = MeasureOscillators<S>(o, kind, substeps);
  r.energy = MeasureEnergy<S>(o, kind, substeps);
  MeasureModes<S>(o, kind, substeps, r);
  r.nsPerElement = MeasureCost<S>(o, kind, substeps);
  return r;
}

void Num(std::FILE* f, bool ok, double v) {
  if (!ok)
    std::fputs(",unstable", f);
  else if (std::isnan(v))
    std::fputs(",", f);
  else
    std::fprintf(f, ",%.6g", v);
}

}  // namespace

SweepOptions SweepOptions::Quick() {
  SweepOptions o;
  o.integrators = {IntegratorKind::kMsd, IntegratorKind::kRk4};
  o.substeps = {1, 2};
  o.ratios = {1e-2, 1, 3.9};
  o.zetas = {0, 0.1};
  o.fitTicks = 4096;
  o.energyTicks = 10000;
  o.chainMasses = 200;
  o.costRepeats = 5;
  o.costSecondsPerRepeat = 0.0005;
  return o;
}

const char* EnergyInvariantName(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::kMsd:
    case IntegratorKind::kCentredDamping:
    case IntegratorKind::kSymplecticEuler:
      return "stormer: 1/2 v^2 + 1/2 K x[n] x[n-1] (v = (x[n]-x[n-1])/h), exactly conserved";
    case IntegratorKind::kVelocityVerlet:
      return "verlet: 1/2 v^2 + 1/2 K (1 - h^2 K/4) x^2, exactly conserved";
    case IntegratorKind::kRk4:
      return "physical: 1/2 v^2 + 1/2 K x^2 (RK4 conserves no quadratic: it dissipates)";
  }
  return "";
}

double EnergyInvariant(IntegratorKind kind, int substeps, double k, double x, double v) {
  const double h = 1.0 / substeps;
  switch (kind) {
    case IntegratorKind::kMsd:
    case IntegratorKind::kCentredDamping:  // undamped, the same positions as kMsd
    case IntegratorKind::kSymplecticEuler:
      // E_n = ½ ((x[n]-x[n-1])/h)² + ½ K x[n] x[n-1]: with x[n+1] - 2x[n] + x[n-1] = -h²K x[n],
      // E_{n+1} - E_n = ½ (x[n+1]-x[n-1]) (x[n+1] - 2x[n] + x[n-1] + h²K x[n]) / h² = 0.
      return 0.5 * v * v + 0.5 * k * x * (x - v * h);
    case IntegratorKind::kVelocityVerlet:
      // The map's invariant quadratic: Aᵀ Q A = Q for Q = diag(K (1 - h²K/4), 1).
      return 0.5 * v * v + 0.5 * k * (1 - h * h * k / 4) * x * x;
    case IntegratorKind::kRk4:
      return 0.5 * v * v + 0.5 * k * x * x;
  }
  return kNaN;
}

template <typename S>
Model<S> OscillatorBank(IntegratorKind kind, int substeps,
                        const std::vector<std::pair<double, double>>& kd, double amplitude) {
  Model<S> model(1, kind, substeps);
  const int n = static_cast<int>(kd.size());
  model.Reserve(n + 1, n);
  MassDef anchor;
  anchor.mobile = false;
  anchor.position = {-1.0};
  model.AddMass(anchor);
  for (int i = 0; i < n; ++i) {
    MassDef m;
    m.position = {amplitude};
    model.AddMass(m);
    model.AddLink(PlainLink<S>(0, i + 1, kd[i].first, kd[i].second, 1.0));
  }
  return model;
}

template <typename S>
Model<S> ModalChain(IntegratorKind kind, int substeps, int mobile, double topOmega2) {
  auto build = [&](double scale) {
    Model<S> model(2, kind, substeps);
    model.Reserve(mobile + 2, mobile + 1);
    double x = -0.5 * (mobile + 1);  // centred on the origin, where float is finest
    for (int i = 0; i < mobile + 2; ++i) {
      MassDef m;
      m.mobile = i > 0 && i <= mobile;
      m.mass = 1 + 0.5 * std::pow(std::sin(2.3 * i), 2);
      m.position = {x, 0.0};
      model.AddMass(m);
      x += 1 + 0.2 * std::sin(1.3 * i + 0.5);
    }
    const double tension = 0.3;  // one tension in every link: the straight chain is at rest
    for (int i = 0; i <= mobile; ++i) {
      const double k = 1 + 0.4 * std::cos(1.7 * i);
      const double len = 1 + 0.2 * std::sin(1.3 * i + 0.5);
      model.AddLink(PlainLink<S>(i, i + 1, scale * k, 0.0, len - tension / k));
    }
    return model;
  };
  const double top = LinearisedModes(build(1.0)).omega2.maxCoeff();
  return build(topOmega2 / top);
}

template <typename S>
Model<S> CostChain(IntegratorKind kind, int substeps, int masses) {
  Model<S> model(2, kind, substeps);
  model.Reserve(masses, masses - 1);
  for (int i = 0; i < masses; ++i) {
    MassDef m;
    m.mobile = i > 0 && i < masses - 1;
    m.position = {static_cast<double>(i), 0.01 * std::sin(3.0 * i / masses)};
    model.AddMass(m);
  }
  for (int i = 0; i + 1 < masses; ++i) model.AddLink(PlainLink<S>(i, i + 1, 0.1, 0.001, 0.9));
  return model;
}

std::vector<ConfigResult> RunSweep(const SweepOptions& o, const Progress& progress) {
  std::vector<ConfigResult> out;
  for (IntegratorKind kind : o.integrators)
    for (bool isFloat : {false, true})
      for (int s : o.substeps) {
        if (progress)
          progress(std::string(IntegratorName(kind)) + (isFloat ? " float" : " double") + " x" +
                   std::to_string(s));
        out.push_back(isFloat ? RunConfig<float>(o, kind, s) : RunConfig<double>(o, kind, s));
      }
  return out;
}

void WriteSweepCsv(std::FILE* f, const std::vector<ConfigResult>& results) {
  std::fputs(
      "integrator,precision,substeps,k_over_m,zeta,d_over_m,status,omega_expected,"
      "omega_measured,cents_error,tau_expected,tau_measured,decay_error_pct,energy_drift,"
      "energy_wobble,modal_max_cents,modal_rms_cents,ns_per_element\n",
      f);
  for (const ConfigResult& c : results) {
    for (const OscillatorResult& r : c.oscillators) {
      std::fprintf(f, "%s,%s,%d,%.6g,%.6g,%.6g,%s,%.9g", IntegratorName(c.kind),
                   c.isFloat ? "float" : "double", c.substeps, r.kOverM, r.zeta, r.dOverM,
                   r.stable ? "ok" : "unstable", r.omegaExpected);
      Num(f, r.stable, r.omegaMeasured);
      Num(f, r.stable, r.cents);
      if (std::isnan(r.tauExpected))
        std::fputs(",", f);
      else
        std::fprintf(f, ",%.6g", r.tauExpected);
      Num(f, r.stable, r.tauMeasured);
      Num(f, r.stable, r.decayPercent);
      const EnergyResult* e = nullptr;
      if (r.zeta == 0)
        for (const EnergyResult& x : c.energy)
          if (x.kOverM == r.kOverM) e = &x;
      if (e) {
        Num(f, e->stable, e->drift);
        Num(f, e->stable, e->wobble);
      } else {
        std::fputs(",,", f);
      }
      Num(f, c.modalStable, c.modalMaxCents);
      Num(f, c.modalStable, c.modalRmsCents);
      std::fprintf(f, ",%.4g\n", c.nsPerElement);
    }
  }
}

void WritePrewarpCsv(std::FILE* f, std::int64_t ticks) {
  std::fputs(
      "tick_rate,hertz,decay_s,cents_naive,cents_prewarped,decay_error_pct_prewarped,"
      "cents_prewarped_damped_exact\n",
      f);
  struct Target {
    double rate, hertz;
  };
  const Target targets[] = {{1000, 10},   {1000, 50},    {1000, 100},   {1000, 250},   {44100, 110},
                            {44100, 440}, {44100, 1760}, {44100, 7040}, {44100, 14080}};
  for (const Target& t : targets)
    for (double decay : {0.0, 0.5}) {
      const double omega = 2 * std::numbers::pi * t.hertz / t.rate;
      const double d = decay > 0 ? tuning::DampingForDecayTime(decay, 1.0, t.rate) : 0.0;
      auto measure = [&](double k, double* decayError) {
        Model<double> m = OscillatorBank<double>(IntegratorKind::kMsd, 1, {{k, d}}, kAmplitude);
        const auto x = RecordBank(m, 1, ticks);
        const size_t n = UsefulLength(x[0], NoiseFloor<double>() * kAmplitude);
        const OscillationFit fit = FitOscillation(std::span<const double>(x[0].data(), n));
        if (Diverged(x[0], kAmplitude) || !fit.oscillates || fit.radius > 1 + 1e-8) return kNaN;
        if (decayError)
          *decayError = decay > 0 ? 100 * (-1 / std::log(fit.radius) / (decay * t.rate) - 1) : kNaN;
        return Cents(fit.omega, omega);
      };
      double decayError = kNaN;
      const double naive = measure(omega * omega, nullptr);
      const double warped =
          measure(tuning::StiffnessForFrequency(t.hertz, 1.0, t.rate), &decayError);
      // Damped, the roots are sqrt(1 - D/M) e^{±jω} when K/M = 2 - D/M - 2 sqrt(1 - D/M) cos ω.
      const double exact = measure(2 - d - 2 * std::sqrt(1 - d) * std::cos(omega), nullptr);
      std::fprintf(f, "%g,%g,%g", t.rate, t.hertz, decay);
      Num(f, !std::isnan(naive), naive);
      Num(f, !std::isnan(warped), warped);
      if (std::isnan(decayError))
        std::fputs(",", f);
      else
        std::fprintf(f, ",%.6g", decayError);
      Num(f, !std::isnan(exact), exact);
      std::fputc('\n', f);
    }
}

void WriteDivergenceCsv(std::FILE* f, std::int64_t ticks) {
  std::fputs("ticks,rms_difference_relative,max_difference\n", f);
  Model<double> md = ModalChain<double>(IntegratorKind::kMsd, 1, 8, 1.0);
  Model<float> mf = ModalChain<float>(IntegratorKind::kMsd, 1, 8, 1.0);
  const Modes modes = LinearisedModes(md);
  const Eigen::Index n = modes.omega2.size();
  const Eigen::VectorXd start = modes.shapes * Eigen::VectorXd::Constant(n, 1e-2);
  std::vector<double> eq(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int m = modes.dofMass[i], a = modes.dofAxis[i];
    eq[i] = md.Masses().Position(m, a);
    // Start both from the same float-representable positions.
    const float x = static_cast<float>(eq[i] + start(i));
    md.SetPosition(m, a, x);
    mf.SetPosition(m, a, x);
  }
  std::int64_t next = 10;
  for (std::int64_t t = 1; t <= ticks; ++t) {
    md.Step();
    mf.Step();
    if (t != next) continue;
    double diff2 = 0, disp2 = 0, maxDiff = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int m = modes.dofMass[i], a = modes.dofAxis[i];
      const double dd = md.Masses().Position(m, a), df = mf.Masses().Position(m, a);
      diff2 += (dd - df) * (dd - df);
      disp2 += (dd - eq[i]) * (dd - eq[i]);
      maxDiff = std::max(maxDiff, std::abs(dd - df));
    }
    std::fprintf(f, "%lld,%.6g,%.6g\n", static_cast<long long>(t), std::sqrt(diff2 / disp2),
                 maxDiff);
    next *= 10;
  }
}

template Model<float> OscillatorBank(IntegratorKind, int,
                                     const std::vector<std::pair<double, double>>&, double);
template Model<double> OscillatorBank(IntegratorKind, int,
                                      const std::vector<std::pair<double, double>>&, double);
template Model<float> ModalChain(IntegratorKind, int, int, double);
template Model<double> ModalChain(IntegratorKind, int, int, double);
template Model<float> CostChain(IntegratorKind, int, int);
template Model<double> CostChain(IntegratorKind, int, int);

}  // namespace msd::analysis
