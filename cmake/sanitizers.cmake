# Sanitizer and fuzzing builds (issue 6, docs/reliability.md). Included by the top-level
# CMakeLists.txt before any target is created, so the flags reach core, app and tests alike.
#
#   -DGYROPRINT_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer (UB is fatal)
#   -DGYROPRINT_TSAN=ON      ThreadSanitizer (for the oneTBB-parallel EMD/EEMD/Allan/EMDAV tests)
#   -DGYROPRINT_FUZZ=ON      clang only: every target gets -fsanitize=fuzzer-no-link,address,undefined
#                            and the libFuzzer executables in tests/fuzz are added
#
# Only one of them at a time. Third-party libraries (Qt, oneTBB, HDF5) are the uninstrumented
# Debian builds; see docs/reliability.md for what that means for TSan.
option(GYROPRINT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GYROPRINT_TSAN "Build with ThreadSanitizer" OFF)
option(GYROPRINT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies ASan+UBSan)" OFF)

set(_gp_sanitizer_modes 0)
foreach(_gp_opt GYROPRINT_SANITIZE GYROPRINT_TSAN GYROPRINT_FUZZ)
  if(${_gp_opt})
    math(EXPR _gp_sanitizer_modes "${_gp_sanitizer_modes} + 1")
  endif()
endforeach()
if(_gp_sanitizer_modes GREATER 1)
  message(FATAL_ERROR "GYROPRINT_SANITIZE, GYROPRINT_TSAN and GYROPRINT_FUZZ exclude each other")
endif()

if(GYROPRINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "Gyroprint: AddressSanitizer + UndefinedBehaviorSanitizer build")
endif()

if(GYROPRINT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  message(STATUS "Gyroprint: ThreadSanitizer build")
endif()

if(GYROPRINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GYROPRINT_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The fuzz targets need gyroprint_core, CLI11 and the CLI sources, all set up later in the
  # top-level file: read tests/fuzz/CMakeLists.txt once the top-level directory is processed
  # (a deferred call may not add_subdirectory, so it is included; it uses CMAKE_CURRENT_LIST_DIR).
  cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR}
    CALL include ${CMAKE_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  message(STATUS "Gyroprint: libFuzzer build (tests/fuzz)")
endif()
