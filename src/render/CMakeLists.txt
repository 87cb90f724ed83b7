# The renderer: the only part that calls OpenGL and EGL, and no window system: it needs neither
# GLFW nor ImGui, so a render server builds it without the player (MIEN_BUILD_PLAYER=OFF). With
# MIEN_BUILD_RENDERER=OFF mien links no GL library at all and the verbs that draw say so (both
# checked by tests/build_without_player).
#
# mien_graphics is what users of rendering link: empty without graphics, else mien_render plus
# MIEN_HAVE_GRAPHICS=1 for the few #if's that choose between rendering and saying why not.
add_library(mien_graphics INTERFACE)
if(NOT MIEN_BUILD_RENDERER)
  return()
endif()

find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(mien_render STATIC
  camera.cpp
  frame_sequence.cpp
  headless_renderer.cpp
  image.cpp
  lights.cpp
  offscreen_context.cpp
  render_target.cpp
  renderer.cpp
  shaders.cpp
  texture.cpp
  video_encoder.cpp
  yuv420.cpp
)
target_include_directories(mien_render PUBLIC ${MIEN_SOURCE_ROOT}/src)
# glvnd's libOpenGL exports every core entry point and libEGL makes the context: no loader.
target_link_libraries(mien_render
  PUBLIC mien_face mien_source glm::glm
  PRIVATE OpenGL::OpenGL OpenGL::EGL PkgConfig::STB mien_warnings)

target_link_libraries(mien_graphics INTERFACE mien_render)
target_compile_definitions(mien_graphics INTERFACE MIEN_HAVE_GRAPHICS=1)

# The per-pixel loops a video frame pays on the CPU (bench/bench_frame.cpp): vectorised by the
# compiler whatever the build type.
set_source_files_properties(yuv420.cpp image.cpp PROPERTIES COMPILE_OPTIONS "-O3")
