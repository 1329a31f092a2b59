# verify/: constrained-random verification: the cases and their weights, the regression over
# seeds, the shrinker of failing frames and the regression's coverage closure.
add_library(hsvsim_verify
  coverage_closure.cpp
  frame_shrinker.cpp
  regression.cpp
  verify_case.cpp
  verify_weights.cpp)
target_link_libraries(hsvsim_verify PUBLIC hsvsim_sweep)
