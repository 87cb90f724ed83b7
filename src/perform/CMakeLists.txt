# The pipeline from a source (a script, an animation, BML, a captured AU table, a Live Link Face
# take) to a Performance and its speech: the passes of the parts below, in order, and the one
# request every verb and the player make of it. It reads the face part's AU-shape mappings (and
# nothing else of it) to turn a take's ARKit weights back into AUs.

# The ARKit mapping is compiled in, so that `tracks --arkit` and Live Link Face takes need no
# asset folder at run time.
set(MIEN_ARKIT_MAPPING ${MIEN_SOURCE_ROOT}/assets/mappings/arkit.txt)
file(READ ${MIEN_ARKIT_MAPPING} MIEN_ARKIT_MAPPING_TEXT)
configure_file(default_arkit_mapping_text.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/default_arkit_mapping_text.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MIEN_ARKIT_MAPPING})

add_library(mien_perform STATIC
  animation_source.cpp
  arkit_capture.cpp
  arkit_mapping.cpp
  bounded_least_squares.cpp
  bml_source.cpp
  capture_source.cpp
  perform.cpp
  perform_cache.cpp
  perform_request.cpp
  perform_result.cpp
  script_source.cpp
  source_check.cpp
  source_kinds.cpp
  speech_channel.cpp
  staged.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/default_arkit_mapping_text.cpp
)
target_include_directories(mien_perform PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_perform PUBLIC mien_face mien_blend mien_bml mien_schedule mien_script mien_lexicon
                      mien_timing mien_speech mien_facs mien_source mien_files
                      PRIVATE mien_warnings)
# The inverse of the ARKit mapping is a small bounded least-squares problem; Eigen stays inside
# bounded_least_squares.cpp.
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(mien_perform PRIVATE Eigen3::Eigen)
