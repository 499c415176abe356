# Sanitizer and fuzzing builds (docs/reliability.md). Included by the top-level
# CMakeLists.txt before any target is created, so the flags reach core, app and tests alike.
#
#   -DGYROPRINT_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer (UB is fatal)
#   -DGYROPRINT_FUZZ=ON      clang only: implies GYROPRINT_SANITIZE and adds libFuzzer coverage
#                            (-fsanitize=fuzzer-no-link) to every target plus the libFuzzer
#                            executables of tests/fuzz. With BUILD_TESTING on, the same build
#                            runs the ASan+UBSan test suite and the fuzzers (.ci/sanitizers.sh all)
#   -DGYROPRINT_TSAN=ON      ThreadSanitizer (for the oneTBB-parallel EMD/EEMD/Allan/EMDAV tests);
#                            only meaningful with an instrumented oneTBB (TBB_DIR pointing at one,
#                            as .ci/sanitizers.sh tsan does): Debian's libtbb is uninstrumented and
#                            its task hand-offs are invisible to TSan (false reports in every body)
#
# TSan excludes the other two. Every sanitizer build defines GYROPRINT_SANITIZE=1 for the
# compiler (tests use it to skip checks that the sanitizer runtime itself invalidates, such as
# an RSS bound under ASan's quarantine); a TSan build also defines GYROPRINT_TSAN=1.
option(GYROPRINT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GYROPRINT_TSAN "Build with ThreadSanitizer" OFF)
option(GYROPRINT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies ASan+UBSan)" OFF)

# The numerical code is written for no floating-point contraction (GCC's default with
# -std=c++20; core/src/emd/sift_kernels.cpp also says so with a GCC-only pragma). clang
# contracts a*b+c into FMA by default where the target has FMA (its AVX2/AVX-512 kernels),
# which broke the bit-identity tests (tst_emd_reference, tst_sift_kernels) in clang builds.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND (GYROPRINT_SANITIZE OR GYROPRINT_TSAN OR GYROPRINT_FUZZ))
  add_compile_options(-ffp-contract=off)
endif()

if(GYROPRINT_TSAN AND (GYROPRINT_SANITIZE OR GYROPRINT_FUZZ))
  message(FATAL_ERROR "GYROPRINT_TSAN excludes GYROPRINT_SANITIZE and GYROPRINT_FUZZ "
    "(ThreadSanitizer cannot be combined with AddressSanitizer)")
endif()

if(GYROPRINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GYROPRINT_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(GYROPRINT_SANITIZE ON)
  # Coverage feedback for libFuzzer; the fuzz executables add -fsanitize=fuzzer (libFuzzer's main).
  add_compile_options(-fsanitize=fuzzer-no-link)
  # The fuzz targets need gyroprint_core, CLI11 and the CLI sources, all set up later in the
  # top-level file: read tests/fuzz/CMakeLists.txt once the top-level directory is processed
  # (a deferred call may not add_subdirectory, so it is included; it uses CMAKE_CURRENT_LIST_DIR).
  cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR}
    CALL include ${CMAKE_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  message(STATUS "Gyroprint: libFuzzer build (tests/fuzz)")
endif()

if(GYROPRINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(GYROPRINT_SANITIZE=1)
  message(STATUS "Gyroprint: AddressSanitizer + UndefinedBehaviorSanitizer build")
endif()

if(GYROPRINT_TSAN)
  # target_clones makes an ifunc resolver, which the dynamic loader runs while relocating,
  # before the TSan runtime is initialised; clang 14 instruments it (__tsan_func_entry) and
  # every test using core/src/allan/estimators.cpp died with SIGSEGV before main(). In a TSan
  # build the attribute becomes `unused`: each such function is compiled once, for the
  # baseline target (the code paths are the same; the clones only differ in instruction set).
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer "-Dtarget_clones(...)=unused")
  add_link_options(-fsanitize=thread)
  add_compile_definitions(GYROPRINT_SANITIZE=1 GYROPRINT_TSAN=1)
  message(STATUS "Gyroprint: ThreadSanitizer build")
endif()
