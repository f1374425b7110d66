# engine: the MSD physics. No audio or MIDI library is included here.
add_library(msd_engine STATIC
  force_table.cpp
  input_file.cpp
  model.cpp
  model_directory.cpp
  id_index.cpp
  step.cpp
  step_avx2.cpp
  step_avx512.cpp
  kernel_isa.cpp
  stability.cpp
  descriptors.cpp
  model_memory.cpp
  plan.cpp
  tick_threads.cpp
  flock.cpp
  flock_search.cpp
  wide_model.cpp
  wide_step.cpp
  wide_step_avx2.cpp
  wide_step_avx512.cpp
  msd_message.cpp
  msd_name.cpp
  msd_message_text.cpp
  msd_program.cpp
)
target_include_directories(msd_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_engine PUBLIC Eigen3::Eigen Threads::Threads)
add_subdirectory(analysis)  # msd_analysis: the accuracy sweep of issue 6
# sqrt without errno lets the link kernels vectorise; the results do not change.
target_compile_options(msd_engine PRIVATE -fno-math-errno)
# AVX-512F has FMA instructions of its own: without this, GCC would contract a * b + c in the
# AVX-512 kernels into one rounding, and they would no longer give the baseline's bits.
# The gathered layout (gather_kernels.h) holds to the scattering kernels' bits the same way, in
# every instruction set's build.
set_source_files_properties(step.cpp step_avx2.cpp step_avx512.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)
# The wide tick's lane loops select a link's force (eq. 4.18) without a branch; GCC if-converts
# them only when FP exceptions are not observed. Values do not change (no reassociation).
# AVX-512F includes FMA: without -ffp-contract=off GCC fuses a·b + c there, which rounds once
# and changes the bits. tests/engine/test_wide_model.cpp checks them against Model.
set_source_files_properties(wide_step.cpp wide_step_avx2.cpp wide_step_avx512.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
