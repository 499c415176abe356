# The Qt-free C++20 engine, in two layers:
#   gyroprint_numerics  Allan deviations, EMD/EEMD, EMDAV, noise coefficients, spectra and the
#                       recording model: Eigen and oneTBB only, no file or /proc access, no
#                       HDF5, JSON, SQLite or compression (tests/layers checks it)
#   gyroprint_io        readers and writers of recordings and results, spec files, atomic
#                       writes, the HDF5 sandbox, ROS bags, library versions; on top of numerics
# gyroprint_core links both: what the GUI, the CLI, the tests and the tools link.
# Sources are picked up per folder so that every concept lives in its own file without
# touching this list.
set(_gp_src ${CMAKE_CURRENT_SOURCE_DIR}/src)
file(GLOB_RECURSE GYROPRINT_NUMERICS_SOURCES CONFIGURE_DEPENDS
  ${_gp_src}/allan/*.cpp ${_gp_src}/common/*.cpp ${_gp_src}/emd/*.cpp ${_gp_src}/emdav/*.cpp
  ${_gp_src}/noise/*.cpp ${_gp_src}/recording/*.cpp ${_gp_src}/spectrum/*.cpp)
# The versions of HDF5, SQLite, zstd and lz4 are asked of those libraries.
list(REMOVE_ITEM GYROPRINT_NUMERICS_SOURCES ${_gp_src}/common/build_info.cpp)
file(GLOB_RECURSE GYROPRINT_IO_SOURCES CONFIGURE_DEPENDS ${_gp_src}/io/*.cpp)
list(APPEND GYROPRINT_IO_SOURCES ${_gp_src}/common/build_info.cpp)

add_library(gyroprint_numerics STATIC ${GYROPRINT_NUMERICS_SOURCES})
target_include_directories(gyroprint_numerics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${_gp_src})
target_link_libraries(gyroprint_numerics PUBLIC Eigen3::Eigen TBB::tbb PRIVATE gyroprint_warnings)
set_target_properties(gyroprint_numerics PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(gyroprint_io STATIC ${GYROPRINT_IO_SOURCES})
target_include_directories(gyroprint_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${_gp_src})
target_link_libraries(gyroprint_io PUBLIC gyroprint_numerics
  PRIVATE gyroprint_warnings hdf5::hdf5 nlohmann_json::nlohmann_json)
# ROS 2 bags: SQLite for rosbag2 .db3, zstd and lz4 for MCAP chunks.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
target_link_libraries(gyroprint_io PRIVATE SQLite::SQLite3 PkgConfig::ZSTD PkgConfig::LZ4)
if(TARGET FastFloat::fast_float)
  target_link_libraries(gyroprint_io PRIVATE FastFloat::fast_float)
endif()
target_compile_definitions(gyroprint_io PRIVATE
  GYROPRINT_VERSION="${PROJECT_VERSION}")
set_target_properties(gyroprint_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
# src/io/system_load.cpp installs the /proc/loadavg probe of the EMD team policy from a static
# initialiser; nothing calls into it, so every program linking gyroprint_io asks for its symbol.
target_link_options(gyroprint_io INTERFACE "LINKER:-u,gyroprint_io_load_probe")

add_library(gyroprint_core INTERFACE)
target_link_libraries(gyroprint_core INTERFACE gyroprint_io gyroprint_numerics)

include(${PROJECT_SOURCE_DIR}/cmake/hdf5_sandbox.cmake)
