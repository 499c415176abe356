# cmake -DNM=<nm> -DARCHIVE=<libgyroprint_numerics.a> -P no_file_access.cmake
# Fails when an object of ARCHIVE references a function that opens files or directories.
execute_process(COMMAND ${NM} --undefined-only --demangle ${ARCHIVE}
  OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${ARCHIVE}")
endif()
set(forbidden "fopen|freopen|open64|openat|opendir|basic_ifstream|basic_ofstream|basic_fstream|basic_filebuf|std::filesystem|H5[A-Z]|sqlite3_|ZSTD_|LZ4|nlohmann")
string(REGEX MATCHALL "[^\n]*(${forbidden})[^\n]*" hits "${undefined}")
# `open` alone, not as part of a longer name.
string(REGEX MATCHALL "[^\n]* U open\n" plain_open "${undefined}\n")
list(APPEND hits ${plain_open})
if(hits)
  list(JOIN hits "\n" text)
  message(FATAL_ERROR "gyroprint_numerics refers to file access or I/O libraries:\n${text}")
endif()
message(STATUS "gyroprint_numerics: no file access")
