# sweep/: design-space exploration: sweep specifications, point identity and content hashes,
# the sweep directory's state files, results.csv, the child-process job pool (also verify's)
# and the Slurm launcher.
add_library(hsvsim_sweep
  child_process.cpp
  content_hash.cpp
  point_run.cpp
  slurm_launcher.cpp
  sweep_driver.cpp
  sweep_identity.cpp
  sweep_results.cpp
  sweep_spec.cpp
  sweep_state.cpp)
target_link_libraries(hsvsim_sweep PUBLIC hsvsim_report)
