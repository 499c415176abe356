# libFuzzer targets (issue 6, docs/reliability.md). Included (deferred, at the end of the
# top-level CMakeLists.txt) by cmake/sanitizers.cmake when GYROPRINT_FUZZ=ON (clang only); the whole build then carries
# -fsanitize=fuzzer-no-link,address,undefined, and these executables link libFuzzer's main.
#
#   fuzz_text_reader  bytes -> temp file -> read_text_recording / preview_text
#   fuzz_hdf5_reader  bytes -> temp file -> read_hdf5_recording (+ the generic readers)
#   fuzz_cli_options  bytes -> argv -> the real gyroprint-cli CLI11 app (parse only), and
#                     parse_tau_grid / make_tau_grid / parse_estimator / parse_rate_unit
#   fuzz_numeric      bytes -> int16 samples -> emd, compute_deviation, estimate_noise
#
# Run: .ci/sanitizers.sh fuzz [seconds]  (corpus seeds in tests/fuzz/corpus/<target>/)
set(GYROPRINT_FUZZ_TARGETS fuzz_text_reader fuzz_hdf5_reader fuzz_cli_options fuzz_numeric)
set(_gp_fuzz_dir ${CMAKE_CURRENT_LIST_DIR})
foreach(t ${GYROPRINT_FUZZ_TARGETS})
  add_executable(${t} ${_gp_fuzz_dir}/${t}.cpp)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/fuzz)
  target_link_libraries(${t} PRIVATE gyroprint_core)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# The CLI option parser: the command sources of app/cli without its main().
file(GLOB _gp_cli_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/cli/*.cpp)
list(FILTER _gp_cli_sources EXCLUDE REGEX "/main\\.cpp$")
target_sources(fuzz_cli_options PRIVATE ${_gp_cli_sources})
target_include_directories(fuzz_cli_options PRIVATE ${CMAKE_SOURCE_DIR}/app/cli)
target_link_libraries(fuzz_cli_options PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(fuzz_hdf5_reader PRIVATE hdf5::hdf5)
