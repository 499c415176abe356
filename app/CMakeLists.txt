# Thin entry points: gyroprint-cli (command line) and gyroprint (GUI, needs ui/).
file(GLOB GYROPRINT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(gyroprint-cli ${GYROPRINT_CLI_SOURCES})
target_link_libraries(gyroprint-cli PRIVATE gyroprint_core gyroprint_warnings CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(gyroprint-cli PRIVATE GYROPRINT_VERSION="${PROJECT_VERSION}")
# Only main.cpp sees the commit, so a new commit recompiles one file, not the whole CLI.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp PROPERTIES
  COMPILE_DEFINITIONS GYROPRINT_GIT_COMMIT="${GYROPRINT_GIT_COMMIT}")
install(TARGETS gyroprint-cli RUNTIME DESTINATION bin)

if(GYROPRINT_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
