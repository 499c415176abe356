# Thin entry points: gyroprint-cli (command line) and gyroprint (GUI, needs ui/).
# The commands without main(), as a library: the CLI and the option-parser fuzz target link it.
add_library(gyroprint_cli_commands STATIC
  cli/analysis_options.cpp
  cli/batch_names.cpp
  cli/batch_shard.cpp
  cli/cli_common.cpp
  cli/command_allan.cpp
  cli/command_batch.cpp
  cli/command_emd.cpp
  cli/command_emdav.cpp
  cli/command_noise.cpp
  cli/command_psd.cpp
  cli/noise_imu.cpp
  cli/number_checks.cpp
  cli/signals.cpp)
target_include_directories(gyroprint_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(gyroprint_cli_commands PUBLIC gyroprint_core CLI11::CLI11
  nlohmann_json::nlohmann_json PRIVATE gyroprint_warnings)
target_compile_definitions(gyroprint_cli_commands PRIVATE GYROPRINT_VERSION="${PROJECT_VERSION}")
add_executable(gyroprint-cli cli/main.cpp)
target_link_libraries(gyroprint-cli PRIVATE gyroprint_cli_commands gyroprint_warnings)
target_compile_definitions(gyroprint-cli PRIVATE GYROPRINT_VERSION="${PROJECT_VERSION}")
# Only main.cpp sees the commit, so a new commit recompiles one file, not the whole CLI.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp PROPERTIES
  COMPILE_DEFINITIONS GYROPRINT_GIT_COMMIT="${GYROPRINT_GIT_COMMIT}")
install(TARGETS gyroprint-cli RUNTIME DESTINATION bin)

if(GYROPRINT_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
