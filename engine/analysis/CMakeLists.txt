# analysis: measurements on the engine (issue 6): oscillation fits, derived stability limits,
# linearised modes (Eigen) and the accuracy sweep behind `msdsynth accuracy`.
add_library(msd_analysis STATIC
  fit.cpp
  limits.cpp
  modal.cpp
  accuracy.cpp
)
target_link_libraries(msd_analysis PUBLIC msd_engine)
