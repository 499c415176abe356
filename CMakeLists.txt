cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK/MPI CMake config needs it (see docs/building.md).
project(Gyroprint VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GYROPRINT_STRICT "Treat warnings as errors" OFF)
option(GYROPRINT_BUILD_GUI "Build the Qt6/VTK desktop application" ON)
option(GYROPRINT_BUILD_BENCH "Build benchmarks under tests/bench" ON)
include(CTest)
include(cmake/sanitizers.cmake)  # GYROPRINT_SANITIZE, GYROPRINT_TSAN, GYROPRINT_FUZZ

add_library(gyroprint_warnings INTERFACE)
target_compile_options(gyroprint_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual)
if(GYROPRINT_STRICT)
  target_compile_options(gyroprint_warnings INTERFACE -Werror)
endif()

execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE GYROPRINT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GYROPRINT_GIT_COMMIT)
  set(GYROPRINT_GIT_COMMIT "unknown")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(FastFloat QUIET)

add_subdirectory(core)
if(GYROPRINT_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# Desktop integration and the .deb (docs/packaging.md). The demo recordings are installed with
# the GUI (app/gui/CMakeLists.txt).
if(GYROPRINT_BUILD_GUI)
  install(FILES packaging/io.github.gyroprint.Gyroprint.desktop DESTINATION share/applications)
  install(FILES packaging/io.github.gyroprint.Gyroprint.metainfo.xml DESTINATION share/metainfo)
  install(DIRECTORY packaging/icons/hicolor DESTINATION share/icons)
endif()
install(FILES packaging/mime/io.github.gyroprint.Gyroprint.xml DESTINATION share/mime/packages)
include(packaging/cpack.cmake)
