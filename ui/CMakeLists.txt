# gyroprint_ui: Qt6 widgets, Qt Charts panels, the analysis session (worker threads) and the
# VTK fingerprint view.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Charts OpenGLWidgets Concurrent Svg)

# Explicit sources, one folder per concern (docs/gui.md describes each file); headers with a
# Q_OBJECT are found by AUTOMOC next to their .cpp.
set(GYROPRINT_UI_SOURCES
  # app/
  app/app_identity.cpp
  app/gui_app.cpp
  app/gyroprint_icons.qrc
  app/headless_export.cpp
  # charts/
  charts/adev_chart.cpp
  charts/chart_style.cpp
  charts/coefficient_charts.cpp
  charts/imf_viewer.cpp
  charts/noise_share_chart.cpp
  # export/
  export/export_controller.cpp
  export/export_dialog.cpp
  export/export_job.cpp
  export/export_registry.cpp
  export/export_runner.cpp
  export/exporters.cpp
  export/kalibr.cpp
  export/pdf_report.cpp
  export/report_page.cpp
  # fingerprint/
  fingerprint/fingerprint_camera.cpp
  fingerprint/fingerprint_geometry.cpp
  fingerprint/fingerprint_scene.cpp
  fingerprint/fingerprint_text.cpp
  fingerprint/fingerprint_view.cpp
  fingerprint/vtk_surface_format.cpp
  # main/
  main/analysis_control.cpp
  main/axis_bar.cpp
  main/compare_view.cpp
  main/dock_layout.cpp
  main/file_opener.cpp
  main/fingerprint_pane.cpp
  main/load_intake.cpp
  main/load_queue.cpp
  main/main_actions.cpp
  main/main_window.cpp
  main/panel_renderer.cpp
  main/recent_files.cpp
  main/selection_model.cpp
  main/status_line.cpp
  # session/
  session/analysis_runner.cpp
  session/analysis_settings.cpp
  session/dataset.cpp
  session/display_text.cpp
  session/display_units.cpp
  session/session_file.cpp
  session/surface_grid.cpp
  # tasks/
  tasks/background_task.cpp
  tasks/background_tasks.cpp
  # widgets/
  widgets/bag_dialog.cpp
  widgets/coefficient_table.cpp
  widgets/import_dialog.cpp
  widgets/settings_panel.cpp
)
list(TRANSFORM GYROPRINT_UI_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

include(${CMAKE_CURRENT_SOURCE_DIR}/fingerprint/vtk.cmake)
set(GYROPRINT_HAVE_FINGERPRINT_VIEW ON PARENT_SCOPE)

add_library(gyroprint_ui STATIC ${GYROPRINT_UI_SOURCES})
set_target_properties(gyroprint_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(gyroprint_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gyroprint_ui PUBLIC gyroprint_core Qt6::Core Qt6::Gui Qt6::Widgets
  Qt6::Charts Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Svg
  PRIVATE gyroprint_warnings)
target_compile_definitions(gyroprint_ui PUBLIC
  GYROPRINT_VERSION="${PROJECT_VERSION}")
# Only app_identity.cpp sees the commit (--version, About box): a new commit recompiles one file.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/app/app_identity.cpp PROPERTIES
  COMPILE_DEFINITIONS GYROPRINT_GIT_COMMIT="${GYROPRINT_GIT_COMMIT}")
target_compile_definitions(gyroprint_ui PUBLIC GYROPRINT_HAVE_FINGERPRINT_VIEW=1)
gyroprint_fingerprint_link(gyroprint_ui)
