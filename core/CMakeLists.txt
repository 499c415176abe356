# gyroprint_core: Qt-free C++20 engine. Sources are picked up per folder so that
# every concept lives in its own file without touching this list.
file(GLOB_RECURSE GYROPRINT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gyroprint_core STATIC ${GYROPRINT_CORE_SOURCES})
target_include_directories(gyroprint_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyroprint_core PUBLIC Eigen3::Eigen TBB::tbb
  PRIVATE gyroprint_warnings hdf5::hdf5 nlohmann_json::nlohmann_json)
# ROS 2 bags: SQLite for rosbag2 .db3, zstd and lz4 for MCAP chunks.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
target_link_libraries(gyroprint_core PRIVATE SQLite::SQLite3 PkgConfig::ZSTD PkgConfig::LZ4)
if(TARGET FastFloat::fast_float)
  target_link_libraries(gyroprint_core PRIVATE FastFloat::fast_float)
endif()
target_compile_definitions(gyroprint_core PRIVATE
  GYROPRINT_VERSION="${PROJECT_VERSION}")
set_target_properties(gyroprint_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
include(${PROJECT_SOURCE_DIR}/cmake/hdf5_sandbox.cmake)
