# shellcheck shell=bash
# Sourced by scripts/build.sh and scripts/sanitize.sh: what makes a build from scratch faster
# without changing what it builds (issue 25). Each is used only where its tool is installed
# (scripts/setup.sh installs both), so an older checkout's machine still builds.
#  - Ninja schedules the whole tree's compiles as one graph (Make waits at target edges); for a
#    build folder that is already configured, CMake keeps that folder's generator.
#  - lld links the ~40 test and tool executables several times faster than GNU ld.
#  - MSD_TEST_PCH precompiles libstdc++ and GoogleTest once for each larger test executable
#    (tests/CMakeLists.txt): about half of a test file's compile time was parsing them.
#  - A unity build (CMAKE_UNITY_BUILD, batches of 16 source files a target): each batch
#    parses the standard library, GoogleTest and our headers once instead of 16 times.
#    It halves what a build from scratch compiles (docs/design.md, "Build and CI"). A file's
#    file-local names must then differ from those of the other files of its target: CI builds
#    this way, so a clash fails there. MSD_UNITY=0 turns it off (a developer's edit-compile
#    loop recompiles a batch, not a file).
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null 2>&1; then
  export CMAKE_GENERATOR=Ninja
fi
MSD_FAST_BUILD_FLAGS=(-DMSD_TEST_PCH=ON "-DCMAKE_UNITY_BUILD=$([ "${MSD_UNITY:-1}" = 0 ] && echo OFF || echo ON)"
  -DCMAKE_UNITY_BUILD_BATCH_SIZE=16)
if command -v ld.lld >/dev/null 2>&1; then
  MSD_FAST_BUILD_FLAGS+=(-DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld
    -DCMAKE_SHARED_LINKER_FLAGS=-fuse-ld=lld -DCMAKE_MODULE_LINKER_FLAGS=-fuse-ld=lld)
fi
