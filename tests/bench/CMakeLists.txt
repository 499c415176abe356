# Benchmarks: small harnesses, one executable per area (see docs/performance.md).
file(GLOB GYROPRINT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${GYROPRINT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gyroprint_core gyroprint_test_support)
endforeach()
