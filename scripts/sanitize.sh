#!/usr/bin/env bash
# The sanitizer step of CI (issue 11), after scripts/test.sh:
#  1. the unit and integration tests under ASan+UBSan (-fno-sanitize-recover), in build-asan/;
#     the allocation-counting tests stay out (host_rt_safety interposes malloc as ASan does;
#     test_synth's NoAlloc tests count operator new), and so do the tests that need a sound
#     server or a display (e2e_*, gui_*), which scripts/test.sh runs; but the plugin's
#     sanitizer build runs under jalv on a JACK dummy server (lv2_jalv_e2e, issue 28's H23);
#  2. the queue, triple-buffer, snapshot-feed and host tests under TSan, in build-tsan/.
# The fuzz corpora replay in step 1 (fuzz_corpus_*), so a fuzz regression is caught here too.
# Usage: scripts/sanitize.sh [asan|tsan|all] [build|test|all]   (all and all by default):
# `build` configures and builds only the targets whose tests that half runs, `test` runs
# them (after `build`); .ci/run runs each half whole, one after the other (issue 25).
# Soak tests are never run here.
# Both builds compile at -O1 with line tables only (-g1; CMakeLists.txt adds it for
# MSD_SANITIZE), as OSS-Fuzz builds its sanitizer jobs: the reports keep their file:line
# stacks, and the step compiles in less time than at -O2 -g (it is most of CI's run time).
# The tests' own code compiles at -O0 (tests/CMakeLists.txt); the libraries keep -O1.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/build_flags.sh
source scripts/build_flags.sh
flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1"
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" -DMSD_BENCH=OFF "${MSD_FAST_BUILD_FLAGS[@]}")
# The TSan half compiles with clang (scripts/setup.sh installs clang-14) where it is installed:
# 20-36 % less compile time a file than g++ at sanitizer flags (docs/design.md, "Build and CI"); its
# suites (queues, buffers, the engine's threads) do not need the ISA kernels, which only g++
# builds (engine/step_avx2.cpp). The ASan+UBSan half stays g++ so that it runs those kernels.
tsan_compiler=()
if command -v clang++-14 >/dev/null 2>&1; then tsan_compiler=(-DCMAKE_CXX_COMPILER=clang++-14); fi
jobs="$(nproc)"
which="${1:-all}"
step="${2:-all}"
start=$(date +%s)

# The targets of the ASan+UBSan half: every test binary whose tests it runs, msdsynth (for
# test_cli and the golden checks), the corpus replays and the plugin with its gap check (for
# lv2_jalv_e2e). host_rt_safety, the e2e checkers, the GUI and the benchmarks are not built.
asan_targets=(test_engine test_render test_synth test_instruments test_extremes test_gui_raster
  host_tests test_cli msdsynth replay_msd_script replay_scene_toml replay_midi_file
  replay_sound_file replay_terminal_command replay_live_edits replay_osc_packet replay_mesh_file
  test_meshes test_msd_words test_mdl test_mdl_faust msdsynth_lv2 lv2_gap_check test_fuzz_bounds)
asan_excluded='^(host_rt_safety|e2e_|gui_|lint_|lv2_validate|lv2_host|lv2_jalv16|pd_)|NoAlloc|RtSafety'
# The TSan half runs host_tests' thread suites; the RtProbe tests are host_rt_safety's, whose
# interposed malloc TSan's own would clash with, so the half does not build them.
tsan_tests='^(SpscQueue|TripleBuffer|SnapshotFeed|Recorder|TerminalCommand|AudioEngine|LiveSession)'

if [ "$which" = all ] || [ "$which" = asan ]; then
  if [ "$step" = all ] || [ "$step" = build ]; then
    cmake -S . -B build-asan "${flags[@]}" -DMSD_SANITIZE=address,undefined >/dev/null
    cmake --build build-asan -j"$jobs" --target "${asan_targets[@]}"
    echo "sanitize: ASan+UBSan built after $(( $(date +%s) - start )) s"
  fi
  if [ "$step" = all ] || [ "$step" = test ]; then
    ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
      ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE soak -E "$asan_excluded"
    echo "sanitize: ASan+UBSan passed after $(( $(date +%s) - start )) s"
  fi
fi

if [ "$which" = all ] || [ "$which" = tsan ]; then
  if [ "$step" = all ] || [ "$step" = build ]; then
    cmake -S . -B build-tsan "${flags[@]}" "${tsan_compiler[@]}" -DMSD_SANITIZE=thread >/dev/null
    cmake --build build-tsan -j"$jobs" --target host_tests
    echo "sanitize: TSan built after $(( $(date +%s) - start )) s"
  fi
  if [ "$step" = all ] || [ "$step" = test ]; then
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" \
      ctest --test-dir build-tsan --output-on-failure -j"$jobs" -R "$tsan_tests"
    echo "sanitize: TSan passed after $(( $(date +%s) - start )) s"
  fi
fi
