// The state of a scene's model at load: what `reset` puts back (§4.3.2's reset message) and
// what the control thread's copy of the model starts from (instruments/play/edit_mailbox.h).
//
// A copy made at load doubles the memory a player writes before it plays, and on a big scene
// writing fresh memory is most of the load (the kernel zeroes each page first: 0.35-0.45 GB/s
// on the test machine; docs/reliability.md, "Big scenes"). So the state at load can also be
// made later, at its first use, by building the scene's model again with the same function:
// the build is deterministic, so the model made later is the model made at load. That first
// use is on the control thread: the first edit (whose copy of the model starts here) or a
// wide layout. The audio thread only reads it, through Ready(), and only `reset` does; an
// edit's `reset` was prepared on the copy, which made the state first, and the edit reached
// the audio thread through the command queue after that (release, then acquire).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>

#include "engine/model.h"

namespace msd {

template <typename S>
class LoadState {
 public:
  // Made now: `model` is the state at load.
  explicit LoadState(Model<S> model) { Publish(std::move(model)); }
  // Made at the first Get(), by `build` (which must give the model as it was at load).
  explicit LoadState(std::function<Model<S>()> build) : build_(std::move(build)) {}

  // Off the audio thread: the state at load, made now if it was not yet.
  const Model<S>& Get() {
    std::call_once(once_, [this] {
      if (build_) Publish(build_());
      build_ = nullptr;  // and what it held (the scene) with it
    });
    return *made_;
  }
  // The audio thread: the state at load, or null if nothing has asked for it yet.
  const Model<S>* Ready() const noexcept { return ready_.load(std::memory_order_acquire); }

 private:
  void Publish(Model<S> model) {
    made_ = std::make_unique<const Model<S>>(std::move(model));
    ready_.store(made_.get(), std::memory_order_release);
  }

  std::function<Model<S>()> build_;
  std::unique_ptr<const Model<S>> made_;
  std::atomic<const Model<S>*> ready_{nullptr};
  std::once_flag once_;
};

}  // namespace msd
