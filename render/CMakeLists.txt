# The renderer: EGL and OSMesa contexts (opened at run time), sphere impostors, cairo overlays, PNG. Knows nothing of collisions.
set(shader_files
  ${PROJECT_SOURCE_DIR}/shaders/sphere.vert
  ${PROJECT_SOURCE_DIR}/shaders/sphere.frag
  ${PROJECT_SOURCE_DIR}/shaders/line.vert
  ${PROJECT_SOURCE_DIR}/shaders/line.frag
)
set(shader_header ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders.h)
embed_text(${shader_header} FILES ${shader_files} NAMESPACE render::shaders WHAT "the shader sources of shaders/")

find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(PNG REQUIRED)

add_library(vibrobox_render STATIC
  backend_choice.cpp
  camera.cpp
  framing.cpp
  markup.cpp
  plot.cpp
  plot_data.cpp
  plot_layout.cpp
  ticks.cpp
  colormap.cpp
  contact_sheet.cpp
  egl_context.cpp
  gl_context.cpp
  gl_functions.cpp
  osmesa_context.cpp
  overlay.cpp
  png.cpp
  occlusion.cpp
  renderer.cpp
  shader.cpp
  video.cpp
  video_concat.cpp
  ${shader_header}
)
target_include_directories(vibrobox_render PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vibrobox_render PUBLIC Eigen3::Eigen vibrobox_version PkgConfig::CAIRO PkgConfig::FFMPEG PNG::PNG ${CMAKE_DL_LIBS})
