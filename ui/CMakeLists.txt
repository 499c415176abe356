# gyroprint_ui: Qt6 widgets, Qt Charts panels, the analysis session (worker threads) and,
# once ui/fingerprint/ provides it, the VTK fingerprint view.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Charts OpenGLWidgets Concurrent Svg)

file(GLOB_RECURSE GYROPRINT_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/*.qrc)

# The VTK view is written in parallel; build without it until its sources exist.
set(GYROPRINT_HAVE_FINGERPRINT_VIEW OFF)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fingerprint/fingerprint_view.cpp
   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fingerprint/fingerprint_view.hpp
   AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fingerprint/vtk.cmake)
  set(GYROPRINT_HAVE_FINGERPRINT_VIEW ON)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fingerprint/vtk.cmake)
else()
  list(FILTER GYROPRINT_UI_SOURCES EXCLUDE REGEX "/fingerprint/")
endif()
set(GYROPRINT_HAVE_FINGERPRINT_VIEW ${GYROPRINT_HAVE_FINGERPRINT_VIEW} PARENT_SCOPE)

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
if(GYROPRINT_HAVE_FINGERPRINT_VIEW)
  target_compile_definitions(gyroprint_ui PUBLIC GYROPRINT_HAVE_FINGERPRINT_VIEW=1)
  gyroprint_fingerprint_link(gyroprint_ui)
endif()
