#include "instruments/play/exciters.h"

namespace msd {

void Strike(const NoteBinding& b, int velocity, ModelAccess& physics) noexcept {
  Strike(b, velocity, physics, b.hammerSpeed);
}

void Pluck(const NoteBinding& b, int velocity, ModelAccess& physics) noexcept {
  Pluck(b, velocity, physics, b.amount);
}

void Strike(const NoteBinding& b, int velocity, ModelAccess& physics, double speed127) noexcept {
  const int dims = physics.Dims();
  const double speed = speed127 * velocity / 127.0;
  for (size_t i = 0; i < b.masses.size() && i < b.hammers.size(); ++i) {
    const int target = b.masses[i], hammer = b.hammers[i];
    // The hammer starts where the target is, `contact` back on the axis: the contact link is
    // at its Lmax there, so it pushes from the next tick on as the hammer closes in.
    for (int a = 0; a < dims; ++a) {
      const double x = physics.MassValue(target, a, 0);
      physics.SetPosition(hammer, a, a == b.axis ? x - b.contact : x);
    }
    physics.SetSpeed(hammer, b.axis, speed);
  }
}

void Pluck(const NoteBinding& b, int velocity, ModelAccess& physics, double amount127) noexcept {
  const double amount = amount127 * velocity / 127.0;
  for (int target : b.masses)
    physics.SetPosition(target, b.axis, physics.MassValue(target, b.axis, 0) + amount);
}

}  // namespace msd
