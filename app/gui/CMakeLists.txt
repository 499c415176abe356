# gyroprint: the Qt6 desktop application (a thin main over gyroprint_ui).
add_executable(gyroprint main.cpp)
target_link_libraries(gyroprint PRIVATE gyroprint_ui gyroprint_warnings)
install(TARGETS gyroprint RUNTIME DESTINATION bin)
# --demo looks for <exe>/../share/gyroprint/demo: installed there, and copied there in the build
# tree, so that no machine path is compiled into the program.
set(GYROPRINT_BUILD_DEMO_DIR ${CMAKE_BINARY_DIR}/app/share/gyroprint/demo)
add_custom_command(TARGET gyroprint POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GYROPRINT_BUILD_DEMO_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_SOURCE_DIR}/resources/demo/fog_demo.csv
          ${CMAKE_SOURCE_DIR}/resources/demo/mems_demo.csv ${GYROPRINT_BUILD_DEMO_DIR}
  VERBATIM)
install(FILES ${CMAKE_SOURCE_DIR}/resources/demo/fog_demo.csv ${CMAKE_SOURCE_DIR}/resources/demo/mems_demo.csv
  DESTINATION share/gyroprint/demo)
