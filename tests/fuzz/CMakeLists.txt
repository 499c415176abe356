# libFuzzer targets (docs/reliability.md). Included (deferred, at the end of the
# top-level CMakeLists.txt) by cmake/sanitizers.cmake when GYROPRINT_FUZZ=ON (clang only); the whole build then carries
# -fsanitize=fuzzer-no-link,address,undefined, and these executables link libFuzzer's main.
#
#   fuzz_text_reader  bytes -> temp file -> read_text_recording / preview_text
#   fuzz_hdf5_reader  bytes -> temp file -> read_hdf5_recording, read_hdf5_string_attribute
#                     (through the helper process: what the application runs)
#   fuzz_hdf5_inprocess      the same readers and the dataset/attribute batch with libhdf5 in
#                     this process (h5sandbox::*_in_process): real coverage of the HDF5 code
#   fuzz_results_inprocess   bytes -> temp file -> read_emdav_results, libhdf5 in this process
#   fuzz_cli_options  bytes -> argv -> the real gyroprint-cli CLI11 app (parse only), and
#                     parse_tau_grid / make_tau_grid / parse_estimator / parse_rate_unit
#   fuzz_numeric      bytes -> int16 samples -> emd, compute_deviation, estimate_noise
#
# Run: .ci/sanitizers.sh fuzz [seconds]  (corpus seeds in tests/fuzz/corpus/<target>/)
set(GYROPRINT_FUZZ_TARGETS fuzz_text_reader fuzz_hdf5_reader fuzz_cli_options fuzz_numeric fuzz_hdf5_inprocess
  fuzz_results_inprocess)
set(_gp_fuzz_dir ${CMAKE_CURRENT_LIST_DIR})
foreach(t ${GYROPRINT_FUZZ_TARGETS})
  add_executable(${t} ${_gp_fuzz_dir}/${t}.cpp)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/fuzz)
  target_link_libraries(${t} PRIVATE gyroprint_core)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# The CLI option parser: the command sources of app/cli without its main().
target_link_libraries(fuzz_cli_options PRIVATE gyroprint_cli_commands)
target_link_libraries(fuzz_hdf5_reader PRIVATE hdf5::hdf5)
# The in-process targets call the core's private HDF5 entry points (core/src/io/hdf5_internal.hpp).
foreach(t fuzz_hdf5_inprocess fuzz_results_inprocess)
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
  target_link_libraries(${t} PRIVATE hdf5::hdf5)
endforeach()
