# VTK 9.1 + Qt6 for the fingerprint view (ui/fingerprint).  include() this from ui/CMakeLists.txt
# BEFORE creating gyroprint_ui, then call gyroprint_fingerprint_link(gyroprint_ui) after it.
#
#   include(${CMAKE_CURRENT_SOURCE_DIR}/fingerprint/vtk.cmake)
#   add_library(gyroprint_ui STATIC ${sources})
#   gyroprint_fingerprint_link(gyroprint_ui)
#
# Notes (see /work/shared/notes/qt6-vtk-on-debian12.md):
#  - project() must enable C; MPI::MPI_C must exist before find_package(VTK) (Debian's VTK::mpi).
#  - Always list VTK components (without them VTK looks for Qt5).
#  - vtk_module_autoinit is mandatory, else nothing renders.  It adds PRIVATE compile definitions;
#    all TUs that include VTK rendering headers live in gyroprint_ui (fingerprint_view.cpp), which
#    the final executable links, so the factory overrides are registered.
#  - Do NOT use VTK::GUISupportQt / QVTKOpenGLNativeWidget (Qt5 build).
#  - Run with QT_XCB_GL_INTEGRATION=xcb_glx (Debian's GLEW is GLX-only).

find_package(MPI REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms CommonExecutionModel
  FiltersCore FiltersGeneral FiltersGeometry FiltersSources
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle IOImage)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets)

set(GYROPRINT_FINGERPRINT_VTK_LIBRARIES ${VTK_LIBRARIES})

function(gyroprint_fingerprint_link target)
  target_link_libraries(${target} PUBLIC Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL
    Qt6::OpenGLWidgets ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()
