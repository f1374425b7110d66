# engine: the MSD physics. No audio or MIDI library is included here.
add_library(msd_engine STATIC
  force_table.cpp
  model.cpp
  step.cpp
  step_avx2.cpp
  kernel_isa.cpp
  stability.cpp
  descriptors.cpp
  model_memory.cpp
  plan.cpp
  msd_message.cpp
  msd_message_text.cpp
  msd_program.cpp
)
target_include_directories(msd_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(msd_engine PUBLIC Eigen3::Eigen)
add_subdirectory(analysis)  # msd_analysis: the accuracy sweep of issue 6
# sqrt without errno lets the link kernels vectorise; the results do not change.
target_compile_options(msd_engine PRIVATE -fno-math-errno)
