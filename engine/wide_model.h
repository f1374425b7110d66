// Many copies of one model, laid out across copies and ticked as one wide model (issue 17,
// [scene] polyphony). The copies share their structure (masses, links, which mass each link
// joins, L0, Lmin, Lmax, M, walls); each has its own state (x[n], x[n-1], forces, L[n-1]) and
// its own K and D (a retuned note, a release). Every per-copy value sits in lanes: row r of
// a copy is at [group][r][lane], kGroup lanes to a group, so the report's link stage
// (eq. 4.10-4.18) and mass stage (eq. 4.5-4.7) run the same operation on kGroup copies at once
// (stride 1 across lanes: the compiler vectorises them, sqrt and division included).
//
// Same bits as Model<S>::Step on each copy: every lane performs the operations of the model's
// general path in the same order (forces summed in link order, F = (K (L - L0) + D dL) / L,
// x[n+1] = F/M + 2 x[n] - x[n-1] clamped to the walls), and IEEE sqrt, division and the
// clamps round the same at any vector width. tests/engine/test_wide_model.cpp checks it.
//
// What it covers (Supports): the report's scheme with one substep, 1 to 3 axes, and plain
// links with P = 1 and no ground damping (Lmin and Lmax allowed: a strike's contact link).
// A model outside that is ticked copy by copy instead. No grab. The guard resets a diverged
// mass of a copy to rest, as the model's does.
//
// Threads: built off the audio thread (allocates); every other call is index based, never
// allocates, and belongs to the thread that owns it.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/model.h"

namespace msd {

// The instruction sets the wide tick is compiled for (wide_step*.cpp). The same bits in each.
enum class WideIsa { kBaseline, kAvx2, kAvx512 };
bool WideIsaAvailable(WideIsa isa);
WideIsa BestWideIsa();  // MSD_KERNEL_ISA=baseline forces the baseline, as for Model
const char* WideIsaName(WideIsa isa);

// The view one group's tick works on (engine/wide_kernels.h).
template <typename S>
struct WideRows {
  int dims = 0, masses = 0, links = 0;
  const int* m1 = nullptr;
  const int* m2 = nullptr;
  const S* l0 = nullptr;
  const S* lMin = nullptr;
  const S* lMax = nullptr;
  const S* invMass = nullptr;  // 1/M, 0 for a fixed mass
  const std::uint8_t* mobile = nullptr;
  const S* wallMin = nullptr;
  const S* wallMax = nullptr;
  const S* laneWallMin = nullptr;  // the same, one per row of a mass and lane (Dims() x kGroup)
  const S* laneWallMax = nullptr;
  S guardLimit = 0;
  // The group's lanes.
  const S* pos = nullptr;
  S* prev = nullptr;  // x[n-1] in, x[n+1] out
  S* force = nullptr;
  const S* ext = nullptr;
  // Per link: bit 0 when it is the first link (in link order) on its mass 1, bit 1 on its
  // mass 2. Set (else null) when no force message waits in the group and every mass has a
  // link: each mass's force row then starts at its first link, 0 - F·d or 0 + F·d, the
  // bits of adding to a row copied from the zero messages, without that copy.
  const std::uint8_t* fresh = nullptr;
  const S* k = nullptr;
  const S* d = nullptr;
  S* prevL = nullptr;
};

template <typename S>
using WideTick = bool (*)(const WideRows<S>&);  // true when the guard must look

template <typename S>
class WideModel {
 public:
  // Lanes to a group: one 64-byte vector (AVX-512) of S.
  static constexpr int kGroup = static_cast<int>(64 / sizeof(S));

  // Whether `model` can be ticked wide; if not, why (for a load-time note).
  static bool Supports(const Model<S>& model, std::string* why = nullptr);

  // `lanes` copies of `atLoad`, each in its state there. Off the audio thread (allocates).
  // Throws std::invalid_argument when !Supports(atLoad).
  WideModel(const Model<S>& atLoad, int lanes);

  int Lanes() const { return lanes_; }
  int Groups() const { return groups_; }
  int Dims() const { return dims_; }
  int MassCount() const { return masses_; }
  int LinkCount() const { return links_; }
  const Model<S>& AtLoad() const { return atLoad_; }  // ids and names

  // Puts copy `lane` back to the state at load (K and D included).
  void ResetLane(int lane) noexcept;
  // One tick of every group whose bit is set in `groups` (bit g: lanes g·kGroup and up);
  // the other groups' lanes are left as they are.
  void Step(std::uint64_t groups) noexcept;

  // Per copy, as the model's calls of the same names (indices, not creation numbers).
  void AddForce(int lane, int mass, int axis, S f) noexcept;
  void SetPosition(int lane, int mass, int axis, S x) noexcept;
  void SetSpeed(int lane, int mass, int axis, S v) noexcept;
  void SetStiffness(int lane, int link, S k) noexcept;
  void SetDamping(int lane, int link, S d) noexcept;
  // L0 is shared by the lanes (a value of the structure here): it changes for every copy.
  void SetRestLength(int link, S l0) noexcept {
    if (std::isfinite(l0)) l0_[link] = l0;
  }
  S Position(int lane, int mass, int axis) const { return pos_[Group(lane)][At(lane, mass, axis)]; }
  S Speed(int lane, int mass, int axis) const;
  S Force(int lane, int mass, int axis) const {
    return force_[GroupBase(lane) + At(lane, mass, axis)];
  }
  S Stiffness(int lane, int link) const { return k_[LinkAt(lane, link)]; }
  S Damping(int lane, int link) const { return d_[LinkAt(lane, link)]; }
  std::uint64_t GuardEvents(int lane) const { return guardEvents_[lane]; }

  // Tests and benchmarks: the instruction set the tick runs in (false: not available).
  bool SetIsa(WideIsa isa);
  WideIsa Isa() const { return isa_; }

 private:
  int Group(int lane) const { return lane / kGroup; }
  std::size_t GroupBase(int lane) const {
    return static_cast<std::size_t>(Group(lane)) * masses_ * dims_ * kGroup;
  }
  // Offset of (mass, axis) of `lane` within its group's block.
  std::size_t At(int lane, int mass, int axis) const {
    return (static_cast<std::size_t>(mass) * dims_ + axis) * kGroup + lane % kGroup;
  }
  std::size_t LinkAt(int lane, int link) const {
    return (static_cast<std::size_t>(Group(lane)) * links_ + link) * kGroup + lane % kGroup;
  }
  S LaneLength(int lane, int link) const;  // L[n] from the positions, as Model::Length
  void ResetLinkLengths(int lane, int mass);
  void Guard(int group);

  Model<S> atLoad_;
  int lanes_, groups_, dims_, masses_, links_;
  // Shared structure.
  std::vector<int> m1_, m2_;
  std::vector<S> l0_, lMin_, lMax_, invMass_, rest_, wallMin_, wallMax_;
  std::vector<S> laneWallMin_, laneWallMax_;
  std::vector<std::uint8_t> mobile_;
  std::vector<std::vector<int>> linksOfMass_;
  std::vector<std::uint8_t> linkFresh_;  // WideRows::fresh; empty when a mass has no link
  S guardLimit_;
  // The state at load, per row (a copy's reset).
  std::vector<S> loadPos_, loadPrev_, loadForce_, loadExt_, loadK_, loadD_, loadPrevL_;
  bool loadExtPending_ = false;
  // Per-lane state: two position blocks, x[n] and x[n-1], whose roles swap per group.
  std::vector<S> posA_, posB_, force_, ext_, k_, d_, prevL_;
  std::vector<S*> pos_, prev_;              // per group
  std::vector<std::uint8_t> extPending_;    // per group
  std::vector<std::uint64_t> guardEvents_;  // per lane
  WideIsa isa_ = WideIsa::kBaseline;
  WideTick<S> tick_ = nullptr;
};

extern template class WideModel<float>;
extern template class WideModel<double>;

// The kernels per instruction set (nullptr where the build lacks one).
template <typename S>
WideTick<S> WideTickFor(WideIsa isa, int dims);

}  // namespace msd
