configure_file(mien_version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/mien_version.h @ONLY)

# Everything of the command line except main(), so tests can run verbs in-process.
add_library(mien_cli STATIC
  allow_path_option.cpp
  arguments.cpp
  face_choice.cpp
  head_stills.cpp
  option_table.cpp
  output_option.cpp
  performance_options.cpp
  progress_bar.cpp
  verb_arguments.cpp
  verb_aus.cpp
  verb_batch.cpp
  verb_check.cpp
  verb_convert.cpp
  verb_export.cpp
  verb_face.cpp
  verb_help.cpp
  verb_lexicon.cpp
  verb_play.cpp
  verb_pose.cpp
  verb_render.cpp
  verb_rig.cpp
  verb_speak.cpp
  verb_suggest.cpp
  verb_tracks.cpp
  verb_version.cpp
  view_option.cpp
  verbs.cpp
)
target_include_directories(mien_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(mien_cli PUBLIC mien_core PRIVATE mien_warnings)
target_link_libraries(mien_cli PRIVATE mien_graphics)  # rendering verbs; empty without the player
target_link_libraries(mien_cli PRIVATE mien_player)    # `play`; empty without the player

add_executable(mien main.cpp)
target_link_libraries(mien PRIVATE mien_cli mien_warnings)
set_target_properties(mien PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
