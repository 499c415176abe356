# Every tests/core/**/tst_*.cpp, tests/cli/tst_*.cpp, tests/faults/tst_*.cpp (fault injection:
# docs/reliability.md) and tests/ui/tst_*.cpp is one Qt Test executable registered with CTest
# under its file name.
find_package(Qt6 REQUIRED COMPONENTS Core Test)
set(CMAKE_AUTOMOC ON)

set(GYROPRINT_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(GYROPRINT_REFERENCE_DIR ${CMAKE_SOURCE_DIR}/tests/reference)

function(gyroprint_add_qtest src)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${ARGN})
  target_link_libraries(${name} PRIVATE gyroprint_core gyroprint_test_support Qt6::Test gyroprint_warnings)
  target_compile_definitions(${name} PRIVATE
    GYROPRINT_TEST_DATA="${GYROPRINT_TEST_DATA}"
    GYROPRINT_REFERENCE_DIR="${GYROPRINT_REFERENCE_DIR}"
    GYROPRINT_CLI="$<TARGET_FILE:gyroprint-cli>")
  if(src MATCHES "/(cli|faults)/")
    add_dependencies(${name} gyroprint-cli)
  endif()
  add_test(NAME ${name} COMMAND ${name})
endfunction()

file(GLOB GYROPRINT_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(gyroprint_test_support STATIC ${GYROPRINT_TEST_SUPPORT})
target_include_directories(gyroprint_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
find_package(ZLIB REQUIRED)
target_link_libraries(gyroprint_test_support PUBLIC gyroprint_core PRIVATE ZLIB::ZLIB)

file(GLOB_RECURSE GYROPRINT_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/tst_*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/tst_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/faults/tst_*.cpp)
foreach(t ${GYROPRINT_CORE_TESTS})
  gyroprint_add_qtest(${t})
endforeach()

add_subdirectory(layers)

if(GYROPRINT_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
if(GYROPRINT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# tst_results_corrupt compares the sandboxed results reader with the in-process one (core/src/io/hdf5_internal.hpp).
# tst_total_theo compares the two algorithms of the total estimators (core/src/allan).
if(TARGET tst_total_theo)
  target_include_directories(tst_total_theo PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
endif()
if(TARGET tst_results_corrupt)
  target_include_directories(tst_results_corrupt PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
endif()
# These fault tests craft or edit HDF5 files through the HDF5 C API.
foreach(t tst_fault_results_layout tst_fault_hdf5_links)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE hdf5::hdf5)
  endif()
endforeach()
