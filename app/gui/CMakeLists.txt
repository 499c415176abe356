# gyroprint: the Qt6 desktop application (a thin main over gyroprint_ui).
add_executable(gyroprint main.cpp)
target_link_libraries(gyroprint PRIVATE gyroprint_ui gyroprint_warnings)
install(TARGETS gyroprint RUNTIME DESTINATION bin)
# --demo looks for <exe>/../share/gyroprint/demo first.
install(FILES ${CMAKE_SOURCE_DIR}/resources/demo/fog_demo.csv ${CMAKE_SOURCE_DIR}/resources/demo/mems_demo.csv
  DESTINATION share/gyroprint/demo)
