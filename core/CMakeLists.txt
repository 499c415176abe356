# The Qt-free C++20 engine, in two layers:
#   gyroprint_numerics  Allan deviations, EMD/EEMD, EMDAV, noise coefficients, spectra and the
#                       recording model: Eigen and oneTBB only, no file or /proc access, no
#                       HDF5, JSON, SQLite or compression (tests/layers checks it)
#   gyroprint_io        readers and writers of recordings and results, spec files, atomic
#                       writes, the HDF5 sandbox, ROS bags, library versions; on top of numerics
# gyroprint_core links both: what the GUI, the CLI, the tests and the tools link.
# Every source is listed once, below, in the library it belongs to.

set(GYROPRINT_NUMERICS_SOURCES
  # allan
  src/allan/confidence.cpp
  src/allan/estimators.cpp
  src/allan/tau_grid.cpp
  src/allan/theo_estimators.cpp
  src/allan/total_estimators.cpp
  # common
  src/common/huge_pages.cpp
  src/common/printable_text.cpp
  # emd
  src/emd/emd.cpp
  src/emd/emd_settings.cpp
  src/emd/emd_workspace.cpp
  src/emd/ensemble.cpp
  src/emd/extrema.cpp
  src/emd/imf_extraction.cpp
  src/emd/local_refinement.cpp
  src/emd/sift_kernels.cpp
  src/emd/sift_team.cpp
  src/emd/sift_team_policy.cpp
  src/emd/spline.cpp
  # emdav
  src/emdav/emdav.cpp
  src/emdav/emdav_settings.cpp
  src/emdav/recommend_level.cpp
  src/emdav/ridge.cpp
  # noise
  src/noise/noise_coefficients.cpp
  src/noise/noise_estimate.cpp
  src/noise/noise_spec.cpp
  src/noise/sensor_features.cpp
  src/noise/series_noise.cpp
  # recording
  src/recording/sensor_columns.cpp
  src/recording/timestamp_check.cpp
  src/recording/units.cpp
  # spectrum
  src/spectrum/welch_psd.cpp)

# The in-process HDF5 readers, which the helper executable gyroprint-hdf5-reader runs
# (cmake/hdf5_sandbox.cmake) and gyroprint_io contains (the fuzz targets and tests call them).
set(GYROPRINT_HDF5_READER_SOURCES
  # io
  src/io/hdf5_access.cpp
  src/io/hdf5_queries.cpp
  src/io/hdf5_read_primitives.cpp
  src/io/hdf5_recording_reader.cpp)

set(GYROPRINT_IO_SOURCES
  # common: the versions of HDF5, SQLite, zstd and lz4 are asked of those libraries
  src/common/build_info.cpp
  # io
  src/io/atomic_write.cpp
  src/io/coefficient_details_json.cpp
  src/io/comment_rate.cpp
  src/io/emdav_results_file.cpp
  src/io/file_set.cpp
  src/io/hdf5_builder.cpp
  src/io/hdf5_decomposition_writer.cpp
  src/io/hdf5_recording_writer.cpp
  src/io/hdf5_sandbox.cpp
  src/io/import_profile.cpp
  src/io/imu_noise_summary.cpp
  src/io/imu_noise_yaml.cpp
  src/io/input_source.cpp
  src/io/kalibr_writer.cpp
  src/io/mapping_guard.cpp
  src/io/noise_spec_file.cpp
  src/io/output_guard.cpp
  src/io/recording_reader.cpp
  src/io/results_writer.cpp
  src/io/system_load.cpp
  src/io/temp_files.cpp
  src/io/text_column_plan.cpp
  src/io/text_format.cpp
  src/io/text_layout.cpp
  src/io/text_preview.cpp
  src/io/text_reader.cpp
  # io/rosbag
  src/io/rosbag/cdr_imu.cpp
  src/io/rosbag/codec.cpp
  src/io/rosbag/db3_reader.cpp
  src/io/rosbag/mcap_reader.cpp
  src/io/rosbag/ros_bag.cpp)

add_library(gyroprint_numerics STATIC ${GYROPRINT_NUMERICS_SOURCES})
target_include_directories(gyroprint_numerics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyroprint_numerics PUBLIC Eigen3::Eigen TBB::tbb PRIVATE gyroprint_warnings)
set_target_properties(gyroprint_numerics PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Compiled once for both users: an object library's objects go into each target linking it.
add_library(gyroprint_hdf5_reader OBJECT ${GYROPRINT_HDF5_READER_SOURCES})
target_include_directories(gyroprint_hdf5_reader PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyroprint_hdf5_reader PUBLIC gyroprint_numerics hdf5::hdf5 PRIVATE gyroprint_warnings)
set_target_properties(gyroprint_hdf5_reader PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(gyroprint_io STATIC ${GYROPRINT_IO_SOURCES})
target_include_directories(gyroprint_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gyroprint_io PUBLIC gyroprint_numerics
  PRIVATE gyroprint_hdf5_reader gyroprint_warnings hdf5::hdf5 nlohmann_json::nlohmann_json)
# ROS 2 bags: SQLite for rosbag2 .db3, zstd and lz4 for MCAP chunks.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
target_link_libraries(gyroprint_io PRIVATE SQLite::SQLite3 PkgConfig::ZSTD PkgConfig::LZ4)
if(TARGET FastFloat::fast_float)
  target_link_libraries(gyroprint_io PRIVATE FastFloat::fast_float)
endif()
target_compile_definitions(gyroprint_io PRIVATE
  GYROPRINT_VERSION="${PROJECT_VERSION}")
set_target_properties(gyroprint_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
# src/io/system_load.cpp installs the /proc/loadavg probe of the EMD team policy from a static
# initialiser; nothing calls into it, so every program linking gyroprint_io asks for its symbol.
target_link_options(gyroprint_io INTERFACE "LINKER:-u,gyroprint_io_load_probe")

add_library(gyroprint_core INTERFACE)
target_link_libraries(gyroprint_core INTERFACE gyroprint_io gyroprint_numerics)

include(${PROJECT_SOURCE_DIR}/cmake/hdf5_sandbox.cmake)
