# The live player: GLFW window, OpenGL 3.3 core, Dear ImGui. UI code only; the model comes from
# the parts below. Built only with MIEN_BUILD_PLAYER.
#
# mien_player is what the `play` verb links: empty without the player, else mien_app plus
# MIEN_HAVE_PLAYER=1.
add_library(mien_player INTERFACE)
if(NOT MIEN_BUILD_PLAYER)
  return()
endif()

find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Debian ships Dear ImGui's GLFW and OpenGL3 backends as sources among its examples; they are
# third-party code, so they build without our warning flags.
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(mien_imgui_backends STATIC
  ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(mien_imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(mien_imgui_backends PUBLIC PkgConfig::IMGUI glfw OpenGL::OpenGL)
if(MIEN_SANITIZE OR MIEN_FUZZ)
  # Debian's imgui 1.89 loader (imgui_impl_opengl3_loader.h) fills its union of 54 entry points
  # through an array member declared with 53: the last write stays inside the union, but the
  # bounds check of UndefinedBehaviorSanitizer stops the player at its first frame. Theirs, not
  # ours; the rest of the sanitizers still apply.
  target_compile_options(mien_imgui_backends PRIVATE -fno-sanitize=bounds)
endif()

# The player's model side (no window, no ImGui): testable headless.
add_library(mien_player_session STATIC
  player_session.cpp
)
target_include_directories(mien_player_session PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_player_session PUBLIC mien_core PRIVATE mien_warnings)

find_package(ALSA REQUIRED)

add_library(mien_app STATIC
  au_panel.cpp
  audio_player.cpp
  dictionary_panel.cpp
  help_overlay.cpp
  light_panel.cpp
  mixer_panel.cpp
  player.cpp
  player_state.cpp
  rig_editor_panel.cpp
  script_edits.cpp
  script_panel.cpp
  timeline_panel.cpp
  transport_panel.cpp
  viewport.cpp
)
target_include_directories(mien_app PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_app
  PUBLIC mien_player_session mien_render
  PRIVATE mien_imgui_backends ALSA::ALSA mien_warnings)

target_link_libraries(mien_player INTERFACE mien_app)
target_compile_definitions(mien_player INTERFACE MIEN_HAVE_PLAYER=1)
