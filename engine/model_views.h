// Read-only views of a model's masses and links (issue 25, finding 6: split the way Box2D
// splits a body): Model::Masses() and Model::Links(). What the readers (instruments, hosts,
// the window, the tests) read of the hot rows, by index, without reaching into the Model's
// own surface. A view holds a pointer to its model and is valid while the model lives; what
// it reads is what the model holds at the time of the call. Creation numbers are here too
// (Id); names, tables and the way back from a number to an index are in Model::Directory().
#pragma once

#include <span>

#include "engine/model.h"

namespace msd {

template <typename S>
class MassView {
 public:
  explicit MassView(const Model<S>& model) : m_(&model) {}
  int Count() const { return m_->MassCount(); }
  int Id(int mass) const { return m_->dir_.massId_[mass]; }  // its creation number
  // §4.5.3: x[n], Dims() values.
  const S* Position(int mass) const { return m_->Position(mass); }
  S Position(int mass, int axis) const { return m_->Position(mass, axis); }
  // Speed in model units per tick: x[n] - x[n-1] for the report's scheme (as msd).
  S Speed(int mass, int axis) const { return m_->Speed(mass, axis); }
  // The force the mass received in the last tick (links and messages).
  S Force(int mass, int axis) const { return m_->Force(mass, axis); }
  S Mass(int mass) const { return m_->Mass(mass); }
  bool IsMobile(int mass) const { return m_->IsMobile(mass); }
  // The rest of the state, for a copy laid out elsewhere (engine/wide_model.h): x[n-1], where
  // the guard puts a mass back, and the force messages waiting for the next tick.
  const S* PreviousPosition(int mass) const { return m_->PreviousPosition(mass); }
  S RestPosition(int mass, int axis) const { return m_->RestPosition(mass, axis); }
  std::span<const S> PendingForces() const { return m_->PendingForces(); }
  bool ForcePending() const { return m_->ForcePending(); }
  // Raw rows for descriptors, tests and display: Count() x Dims() values.
  std::span<const S> Positions() const { return m_->Positions(); }
  std::span<const S> Forces() const { return m_->Forces(); }

 private:
  const Model<S>* m_;
};

template <typename S>
class LinkView {
 public:
  explicit LinkView(const Model<S>& model) : m_(&model) {}
  int Count() const { return m_->LinkCount(); }
  int Id(int link) const { return m_->dir_.linkId_[link]; }  // its creation number
  // The linked masses, by index.
  int Mass1(int link) const { return m_->LinkMass1(link); }
  int Mass2(int link) const { return m_->LinkMass2(link); }
  LinkKind Kind(int link) const { return m_->Kind(link); }
  S Stiffness(int link) const { return m_->Stiffness(link); }          // K
  S Damping(int link) const { return m_->Damping(link); }              // D
  S GroundDamping(int link) const { return m_->GroundDamping(link); }  // D2
  S RestLength(int link) const { return m_->RestLength(link); }        // L0
  S MinLength(int link) const { return m_->MinLength(link); }          // Lmin (eq. 4.18)
  S MaxLength(int link) const { return m_->MaxLength(link); }          // Lmax
  S Power(int link) const { return m_->Power(link); }                  // P (eq. 4.19)
  // A series link's damper elongation e (engine/series_link.h), after the last tick; 0 for
  // the other kinds.
  S SeriesElongation(int link) const { return m_->SeriesElongation(link); }
  // The unit vector of a tangential or normal link; zeros for the other kinds.
  const S* Direction(int link) const { return m_->Direction(link); }
  // A table link's table (null for the other kinds).
  const ForceTable* Table(int link) const { return m_->Table(link); }
  // L[n] of the link for its kind, from the current positions; L[n-1].
  S Length(int link) const { return m_->Length(link); }
  S PreviousLength(int link) const { return m_->PreviousLength(link); }

 private:
  const Model<S>* m_;
};

template <typename S>
MassView<S> Model<S>::Masses() const {
  return MassView<S>(*this);
}

template <typename S>
LinkView<S> Model<S>::Links() const {
  return LinkView<S>(*this);
}

}  // namespace msd
