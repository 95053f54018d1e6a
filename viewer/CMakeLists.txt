# Headless renderer: VTK 9 on an OSMesa (default) or EGL context that we create ourselves,
# so no X server or DISPLAY is needed. See docs/render.md ("How headless works").
#
# Targets
#   mot3d_viewer_gl  OBJECT: the GL context + the glX* functions Debian's GLX-built GLEW calls.
#                    Its objects are added to every *executable* that links mot3d_viewer
#                    (INTERFACE sources), because nothing references the glX* symbols at
#                    link time: from a static archive they would silently be left out.
#   mot3d_viewer     STATIC: scene building (pure C++), VTK drawing (renderer.cpp, chart.cpp:
#                    the only VTK translation units), PNG/MP4 and vector (GL2PS) output,
#                    metric plots, sequence loading, render job; qpdf finishes the PDFs.
# Vector output: IOExportGL2PS + RenderingGL2PSOpenGL2 (the GL2PS capture of every actor);
# plots: ChartsCore on RenderingContext2D/ContextOpenGL2. All in Debian's libvtk9.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
             RenderingFreeType RenderingAnnotation RenderingContext2D RenderingContextOpenGL2
             ChartsCore IOExportGL2PS RenderingGL2PSOpenGL2)
# libdeflate for PNG frames: 4x faster than zlib at level 1 (see src/png.cpp).
find_library(MOT3D_LIBDEFLATE libdeflate.so REQUIRED)
find_path(MOT3D_LIBDEFLATE_INCLUDE libdeflate.h REQUIRED)
find_package(Threads REQUIRED)
# FFmpeg's libraries for MP4 output, encoded in-process (src/video.cpp). GLOBAL: the tests
# decode the videos back with them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOT3D_FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libswscale libavutil)
# qpdf finishes every PDF (src/pdf_finish.cpp): page size, compression, embedded fonts.
pkg_check_modules(MOT3D_QPDF REQUIRED IMPORTED_TARGET libqpdf)

string(TOUPPER "${MOT3D_GL}" _gl)
if(_gl STREQUAL "OSMESA")
  find_library(MOT3D_OSMESA_LIBRARY OSMesa REQUIRED)
  find_path(MOT3D_OSMESA_INCLUDE GL/osmesa.h REQUIRED)
  add_library(mot3d_viewer_gl OBJECT src/gl_context_osmesa.cpp src/glx_interposition.cpp)
  target_include_directories(mot3d_viewer_gl PRIVATE ${MOT3D_OSMESA_INCLUDE})
  # libOSMesa must be loaded before libGL/libOpenGL (else gl* calls bind to GLVND and the
  # image is silently wrong): it is listed first in mot3d_viewer's link interface below.
  set(_gl_libs ${MOT3D_OSMESA_LIBRARY})
elseif(_gl STREQUAL "EGL")
  find_library(MOT3D_EGL_LIBRARY EGL REQUIRED)
  find_library(MOT3D_OPENGL_LIBRARY OpenGL REQUIRED)
  find_path(MOT3D_EGL_INCLUDE EGL/egl.h REQUIRED)
  add_library(mot3d_viewer_gl OBJECT src/gl_context_egl.cpp src/glx_interposition.cpp)
  target_include_directories(mot3d_viewer_gl PRIVATE ${MOT3D_EGL_INCLUDE})
  set(_gl_libs ${MOT3D_EGL_LIBRARY} ${MOT3D_OPENGL_LIBRARY})
else()
  message(FATAL_ERROR "MOT3D_GL must be OSMESA or EGL, not '${MOT3D_GL}'")
endif()
target_link_libraries(mot3d_viewer_gl PRIVATE $<BUILD_INTERFACE:mot3d_warnings>)
add_library(mot3d_viewer_gl_kind INTERFACE)  # lets tests know which context they run on
target_compile_definitions(mot3d_viewer_gl_kind INTERFACE MOT3D_VIEWER_GL_${_gl}=1)
message(STATUS "mot3d viewer: GL context ${_gl} (${_gl_libs})")

# Colormaps: assets/colormaps/*.csv compiled in, so the binary needs no data files.
file(GLOB _cmap_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/colormaps/*.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_cmap_files})
set(MOT3D_COLORMAP_ENTRIES "")
foreach(_f ${_cmap_files})
  get_filename_component(_name ${_f} NAME_WE)
  file(STRINGS ${_f} _rows REGEX "^[0-9]+,[0-9]+,[0-9]+$")
  list(LENGTH _rows _n)
  if(NOT _n EQUAL 256)
    message(FATAL_ERROR "${_f}: expected 256 rows r,g,b, found ${_n}")
  endif()
  string(REPLACE ";" "},{" _joined "${_rows}")
  string(APPEND MOT3D_COLORMAP_ENTRIES "    {\"${_name}\", {{{${_joined}}}}},\n")
endforeach()
configure_file(src/colormaps_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/colormaps_data.cpp @ONLY)

# The scene layer: what is drawn (geometry, colours, labels, legend, HUD, event marks) as
# plain data, and the frames' clouds read for drawing. No VTK, no GL: tested on its own
# (tests/scene). Its headers live in scene/include and only there.
add_library(mot3d_scene STATIC
  src/colormap.cpp ${CMAKE_CURRENT_BINARY_DIR}/colormaps_data.cpp
  src/style.cpp
  src/scene.cpp
  src/trajectories.cpp
  src/events.cpp
  src/label_layout.cpp
  src/point_splat.cpp
  src/cost_heatmap.cpp
  src/sequence.cpp)
add_library(mot3d::scene ALIAS mot3d_scene)
target_include_directories(mot3d_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/scene/include>
                                              $<INSTALL_INTERFACE:include>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mot3d_scene PUBLIC mot3d_pointcloud mot3d_io mot3d_core PRIVATE yaml-cpp $<BUILD_INTERFACE:mot3d_warnings>)
set_target_properties(mot3d_scene PROPERTIES EXPORT_NAME scene)
set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_TARGETS mot3d_scene)
set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/scene/include)

# The media writers: PNG (libdeflate), MP4 (FFmpeg's libraries in-process), PDF finishing
# (qpdf, embedded fonts), the frame sink that encodes while the next frame renders. No VTK.
add_library(mot3d_media STATIC
  src/png.cpp
  src/video.cpp
  src/ffmpeg_log.cpp
  src/temporary_file.cpp
  src/frame_sink.cpp
  src/pdf_finish.cpp
  src/pdf_fonts.cpp)
add_library(mot3d::media ALIAS mot3d_media)
target_include_directories(mot3d_media PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/media/include>
                                              $<INSTALL_INTERFACE:include>
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${MOT3D_LIBDEFLATE_INCLUDE})
target_link_libraries(mot3d_media PUBLIC mot3d_scene mot3d_io
                      PRIVATE ${MOT3D_LIBDEFLATE} PkgConfig::MOT3D_FFMPEG PkgConfig::MOT3D_QPDF Threads::Threads
                      $<BUILD_INTERFACE:mot3d_warnings>)
target_compile_definitions(mot3d_media PRIVATE POINTERHOLDER_TRANSITION=4)
set_target_properties(mot3d_media PROPERTIES EXPORT_NAME media)
set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_TARGETS mot3d_media)
set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/media/include)

# The VTK backend (renderer.cpp, chart.cpp, vector_overlay.cpp: the only VTK translation
# units), the render job, plots and figures.
add_library(mot3d_viewer STATIC
  src/render_job.cpp
  src/render_frame.cpp
  src/nuscenes_render.cpp
  src/debug_sheet.cpp
  src/plots.cpp
  src/figure.cpp
  src/chart.cpp
  src/vector_overlay.cpp
  src/renderer.cpp)
add_library(mot3d::viewer ALIAS mot3d_viewer)
target_include_directories(mot3d_viewer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:include>
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_sources(mot3d_viewer INTERFACE $<TARGET_OBJECTS:mot3d_viewer_gl>)
# GL libraries first, so that they precede VTK's libGL/libOpenGL on every link line.
target_link_libraries(mot3d_viewer PUBLIC ${_gl_libs})
target_link_libraries(mot3d_viewer PUBLIC mot3d_media mot3d_scene mot3d_pointcloud mot3d_io mot3d_core mot3d_viewer_gl_kind
                      PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
                      VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
                      VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::ChartsCore
                      VTK::IOExportGL2PS VTK::RenderingGL2PSOpenGL2
                      yaml-cpp ${MOT3D_LIBDEFLATE} PkgConfig::MOT3D_FFMPEG PkgConfig::MOT3D_QPDF Threads::Threads $<BUILD_INTERFACE:mot3d_warnings>)
target_include_directories(mot3d_viewer PRIVATE ${MOT3D_LIBDEFLATE_INCLUDE})
# qpdf 11: its std::shared_ptr API, without the PointerHolder transition warning.
target_compile_definitions(mot3d_viewer PRIVATE POINTERHOLDER_TRANSITION=4)
# Keep the interposed glX* functions in the executable's dynamic symbol table even when
# the linker would not see libGLEW's references (it is an indirect dependency).
target_link_options(mot3d_viewer INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetProcAddress"
  "LINKER:--export-dynamic-symbol=glXQueryVersion"
  "LINKER:--export-dynamic-symbol=glXGetClientString")
vtk_module_autoinit(TARGETS mot3d_viewer MODULES VTK::RenderingCore VTK::RenderingOpenGL2
                    VTK::RenderingFreeType VTK::RenderingAnnotation VTK::RenderingContext2D
                    VTK::RenderingContextOpenGL2 VTK::ChartsCore VTK::IOExportGL2PS
                    VTK::RenderingGL2PSOpenGL2)

# Installed with the other libraries (cmake/Mot3dInstall.cmake): mot3d::viewer, whose
# users also get the GL context objects and the OSMesa/EGL-first link order.
set_target_properties(mot3d_viewer PROPERTIES EXPORT_NAME viewer)
set_target_properties(mot3d_viewer_gl PROPERTIES EXPORT_NAME viewer_gl)
set_target_properties(mot3d_viewer_gl_kind PROPERTIES EXPORT_NAME viewer_gl_kind)
set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_TARGETS mot3d_viewer mot3d_viewer_gl mot3d_viewer_gl_kind)
set_property(GLOBAL APPEND PROPERTY MOT3D_INSTALL_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
