#pragma once

#include <atomic>
#include <cstddef>

// Global operator new/delete are replaced in alloc_counter.cpp for the whole test binary:
// while counting is on, every allocation on any thread is counted.
namespace msd::synth::test {

void StartCountingAllocations();
// Stops counting and returns the number of allocations since StartCountingAllocations().
std::size_t StopCountingAllocations();

}  // namespace msd::synth::test
