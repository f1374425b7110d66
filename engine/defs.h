// Definition structs for the MSD model (report ch. 4): a loader fills them, one struct per
// table of a scene file, and the Model is built from them. Values are in model units,
// Te = 1 (eq. 4.5).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace msd {

class ForceTable;

// The widest space a Model accepts. The report's evolving scale (§5.3.2) needs 13.
inline constexpr int kMaxDims = 32;

// Limits on what a scene file may ask for, checked before anything is allocated
// (docs/scenes.md, "Limits").
inline constexpr long long kMaxMasses = 1LL << 22;  // 4,194,304
inline constexpr long long kMaxLinks = 1LL << 22;
inline constexpr long long kMaxSceneBytes = 1LL << 30;  // 1 GiB

// The kinds of link of §4.3 and §4.4.3, plus the table link of perspective 6.2.
enum class LinkKind : std::uint8_t {
  kPlain,       // Euclidean length, eqs. 4.13-4.17
  kTangential,  // length along a unit vector, eqs. 4.21-4.23
  kNormal,      // length in the hyperplane orthogonal to a vector, eqs. 4.24-4.26
  kTable,       // Euclidean length, spring force read from a table (perspective 6.2)
  kSeries,      // Euclidean length, spring and damper in series (perspective 6.2: Maxwell)
  // 1-D only: the signed difference x = x1 - x2 in place of a length, the interaction of the
  // mass-interaction tools (Faust mi.lib springDamper, mi-gen~ compute_spring_damper):
  // F = K (x - L0) + D (x[n] - x[n-1]) when Lmin < x < Lmax (engine/signed_link.h).
  kSigned,
  // The non-linear 1-D interactions of mi.lib, on the same signed difference; P holds their
  // second coefficient (engine/signed_link.h):
  kSignedQuadratic,  // nlSpringDamper2: K x + P sgn(x) x^2 + D v
  kSignedCubic,      // nlSpringDamper3: K x + P x^3 + D v
  kSignedPluck,      // nlPluck, P the distance scale
  kSignedBow,        // nlBow (piecewise linear), P the velocity scale
  kSignedConstant,   // F = P whatever x: gravity (.mdl massG, mi.lib mass's grav)
  // nlSpringDamperClipped / nlCollisionClipped: K x + P x^3 + D v, clipped to the upper
  // stiffness held in the ground-damping row (D2); L0, Lmin: the collision's threshold.
  kSignedClipped,
  kSignedBowSmooth,  // nlBow of type 1: 0.63 D v exp(-4 (v/P)^2 + 1/2), P the velocity scale
};

// kSigned and the non-linear kinds after it: 1-D, on the signed difference.
inline constexpr bool IsSignedKind(LinkKind k) {
  return k >= LinkKind::kSigned;
}

// How a tick advances the model. kMsd is the report's scheme (eq. 4.5) and the reference.
enum class IntegratorKind : std::uint8_t {
  kMsd,              // x[n+1] = F/M + 2x[n] - x[n-1], damping on L[n] - L[n-1]
  kCentredDamping,   // as kMsd, damping on the centred difference (L[n+1] - L[n-1]) / 2
  kSymplecticEuler,  // v += F(x, v)/M; x += v
  kVelocityVerlet,   // x += v + a/2; v += (a + a')/2
  kRk4,              // classical Runge-Kutta on x' = v, v' = F(x, v)/M
};

// Rows of dims values a mass of the live model holds for `integrator`, as measured through
// Model::MemoryBytes after a tick (rounded up): position, previous position, rest, external
// force and force for every scheme; speed, acceleration and stage rows for the others.
inline constexpr int RowsPerMass(IntegratorKind integrator) {
  switch (integrator) {
    case IntegratorKind::kMsd:
      return 5;
    case IntegratorKind::kRk4:
      return 15;
    default:
      return 9;
  }
}

// A bound on the memory a scene of this size reserves at load, for the 1 GiB check above:
// its definition (a 96-B MassDef and its coordinates beyond the 3 inline, a 152-B LinkDef an
// element) and the live model (the rows above, about 33 B of columns a mass and 86 B a
// link, and an oriented link's vector). BigScene.TheMemoryEstimateBoundsWhatALoadReserves
// holds it to the definition's capacities and Model::MemoryBytes for every integrator, from
// 1 to 32 dims, within 2x. The edit copy of the model and its state at load, made at the
// first edit, are not counted. The report's scheme, up to 3 axes and kMaxSlotFormElements,
// may take the slot form of the gathered layout (Model::BuildSlots: at most 8 slot rows a link,
// as many of ground damping, two rows of the masses' values, 9 B a link); bigger scenes never
// do, so the largest the 1 GiB check takes stay as they were.
inline constexpr long long kMaxSlotFormElements = 1LL << 20;  // masses + links
inline constexpr long long SceneBytesEstimate(long long masses, long long links, int dims,
                                              IntegratorKind integrator) {
  const long long slots =
      integrator == IntegratorKind::kMsd && dims <= 3 && masses + links <= kMaxSlotFormElements
          ? links * (128LL * dims + 9) + masses * 16LL * dims
          : 0;
  return masses * (192LL + 8LL * dims * (RowsPerMass(integrator) + 2)) +
         links * (272LL + 16LL * dims) + slots;
}

// A mass's parameters (§4.2: M, and whether it moves): one struct for the scene's mass
// (MassDef) and the creation call (Model::TryAddMass), as LinkParams is for links.
struct MassParams {
  double mass = 1.0;  // M > 0; refused otherwise
  bool mobile = true;
};

// A mass's definition, with its Boost.Container coordinates, is in engine/mass_def.h: only
// the units that build or read masses include Boost (issue 25).
struct MassDef;

// A link's parameters (§4.3: eqs. 4.13-4.19, and the kinds of §4.4.3): one struct for the
// scene's link (LinkDef), the typed message (MsdMessage, MsdOp) and the creation call
// (Model::TryAddLink).
struct LinkParams {
  LinkKind kind = LinkKind::kPlain;
  double stiffness = 0.0;      // K
  double damping = 0.0;        // D, on the change of length (eq. 4.10); series links: the damper
  double groundDamping = 0.0;  // D2: adds -D2 v to each of the two masses
  double power = 1.0;          // P of eq. 4.19, any real
  double minLength = 0.0;      // Lmin of eq. 4.18
  double maxLength = std::numeric_limits<double>::infinity();  // Lmax of eq. 4.18
  bool hasRestLength = false;  // when false, L0 is the length at creation, as in msd
  double restLength = 0.0;     // L0
};

struct LinkDef : LinkParams {
  std::string name;
  int mass1 = 0;  // creation numbers of the linked masses
  int mass2 = 0;
  std::vector<double> direction;            // tangential and normal links: the vector Xa
  std::shared_ptr<const ForceTable> table;  // table links only
};

}  // namespace msd
