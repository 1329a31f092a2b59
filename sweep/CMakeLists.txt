# sweep/: design-space exploration: sweep specifications, point identity and content hashes,
# the sweep directory's state files, results.csv, two runs or sweeps compared, the
# child-process job pool (also verify's) and the Slurm launcher.

# The sweep's documents (specification, point identity, state files, results.csv) and the
# comparison of two results (hsvsim diff), without SystemC: the parsers' fuzz targets and
# tests link these alone, not the model.
add_library(hsvsim_sweep_documents
  content_hash.cpp
  run_diff.cpp
  sweep_identity.cpp
  sweep_results.cpp
  sweep_spec.cpp
  sweep_state.cpp)
target_link_libraries(hsvsim_sweep_documents PUBLIC hsvsim_frame_source hsvsim_csv_table)

add_library(hsvsim_sweep
  bottleneck_study.cpp
  child_process.cpp
  perturbations.cpp
  point_run.cpp
  slurm_launcher.cpp
  sweep_driver.cpp)
target_link_libraries(hsvsim_sweep PUBLIC hsvsim_sweep_documents hsvsim_report)
