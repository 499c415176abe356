# GUI tests: each tst_*.cpp here is one Qt Test executable linked to gyroprint_ui.
# They drive real widgets in a real window and need an X display (tests/run.sh starts one
# Xvfb for the whole suite); the VTK view needs GLX (QT_XCB_GL_INTEGRATION=xcb_glx).
file(GLOB GYROPRINT_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tst_*.cpp)
if(NOT GYROPRINT_HAVE_FINGERPRINT_VIEW)
  list(FILTER GYROPRINT_UI_TESTS EXCLUDE REGEX "tst_fingerprint_(view|geometry)\\.cpp$")
endif()
foreach(src ${GYROPRINT_UI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE gyroprint_ui gyroprint_core gyroprint_test_support Qt6::Test gyroprint_warnings)
  target_compile_definitions(${name} PRIVATE
    GYROPRINT_TEST_DATA="${GYROPRINT_TEST_DATA}"
    GYROPRINT_DEMO_DIR="${CMAKE_SOURCE_DIR}/resources/demo"
    GYROPRINT_GUI="$<TARGET_FILE:gyroprint>"
    GYROPRINT_CLI="$<TARGET_FILE:gyroprint-cli>")
  # The tests run both programs: building a test builds them too.
  add_dependencies(${name} gyroprint gyroprint-cli)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 ENVIRONMENT
    "QT_XCB_GL_INTEGRATION=xcb_glx;GYROPRINT_DEMO_DIR=${CMAKE_SOURCE_DIR}/resources/demo")
endforeach()
# tst_ecosystem builds small ROS 2 bags with tests/core/rosbag/bag_fixtures.hpp (SQLite, zstd, lz4).
if(TARGET tst_ecosystem)
  find_package(SQLite3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GP_UI_ZSTD REQUIRED IMPORTED_TARGET libzstd)
  pkg_check_modules(GP_UI_LZ4 REQUIRED IMPORTED_TARGET liblz4)
  target_link_libraries(tst_ecosystem PRIVATE SQLite::SQLite3 PkgConfig::GP_UI_ZSTD PkgConfig::GP_UI_LZ4)
endif()
