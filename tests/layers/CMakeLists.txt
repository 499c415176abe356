# The layering of the core (core/CMakeLists.txt): gyroprint_numerics has no HDF5, JSON, SQLite,
# zstd, lz4 or gyroprint_io underneath it, and does no file access of its own. Plain C++
# programs (no Qt Test, so no moc).
set(CMAKE_AUTOMOC OFF)

# Its declared link dependencies.
get_target_property(_gp_numerics_links gyroprint_numerics LINK_LIBRARIES)
get_target_property(_gp_numerics_interface gyroprint_numerics INTERFACE_LINK_LIBRARIES)
foreach(_gp_lib IN LISTS _gp_numerics_links _gp_numerics_interface)
  if(_gp_lib MATCHES "hdf5|HDF5|nlohmann|SQLite|ZSTD|LZ4|zstd|lz4|fast_float|gyroprint_io|gyroprint_core")
    message(FATAL_ERROR "gyroprint_numerics must not link ${_gp_lib} (see core/CMakeLists.txt)")
  endif()
endforeach()

# Its code: every object file linked into a program that has only Eigen and oneTBB besides, so
# a call into any of those libraries fails the link.
add_executable(tst_numerics_only tst_numerics_only.cpp)
target_link_libraries(tst_numerics_only PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,gyroprint_numerics>"
  gyroprint_warnings)
add_test(NAME tst_numerics_only COMMAND tst_numerics_only)

# Its file access: no object of the archive calls the C or C++ file-opening functions (the
# /proc/loadavg probe of the EMD team policy, for one, is io's).
add_test(NAME tst_numerics_no_file_access
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DARCHIVE=$<TARGET_FILE:gyroprint_numerics>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/no_file_access.cmake)

# The other side: linking gyroprint_core installs io's /proc/loadavg probe for the numerics.
add_executable(tst_load_probe_installed tst_load_probe_installed.cpp)
target_include_directories(tst_load_probe_installed PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(tst_load_probe_installed PRIVATE gyroprint_core gyroprint_warnings)
add_test(NAME tst_load_probe_installed COMMAND tst_load_probe_installed)
