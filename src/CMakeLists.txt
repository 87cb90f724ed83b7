# mien_add_part(NAME SOURCES... DEPENDS...): the part NAME (src/NAME) as the static library
# mien_NAME, which sees every header below src/ and links the parts it DEPENDS on, each listed
# above it here; held to the strict warning set.
function(mien_add_part name)
  cmake_parse_arguments(PART "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(mien_${name} STATIC ${PART_SOURCES})
  target_include_directories(mien_${name} PUBLIC ${MIEN_SOURCE_ROOT}/src)
  target_link_libraries(mien_${name} PUBLIC ${PART_DEPENDS})
  target_link_libraries(mien_${name} PRIVATE mien_warnings)
endfunction()

# Parts in data-flow order: a part links only parts listed above it.
add_subdirectory(files)
add_subdirectory(source)
add_subdirectory(facs)
add_subdirectory(lexicon)
add_subdirectory(script)
add_subdirectory(bml)
add_subdirectory(speech)
add_subdirectory(timing)
add_subdirectory(schedule)
add_subdirectory(edit)
add_subdirectory(blend)
# The face before the pipeline: perform reads its AU-shape mappings (ARKit takes); the face
# needs only facs, source and files.
add_subdirectory(face)
add_subdirectory(suggest)
add_subdirectory(perform)
add_subdirectory(batch)
add_subdirectory(export)
add_subdirectory(render)

# The headless core: everything from parsing to mesh deformation. It must never pull in GL,
# GLFW or ImGui; tests/build_without_player proves it.
add_library(mien_core INTERFACE)
target_link_libraries(mien_core INTERFACE mien_files mien_source mien_facs)
target_link_libraries(mien_core INTERFACE mien_lexicon)
target_link_libraries(mien_core INTERFACE mien_script)
target_link_libraries(mien_core INTERFACE mien_bml)
target_link_libraries(mien_core INTERFACE mien_speech)
target_link_libraries(mien_core INTERFACE mien_timing)
target_link_libraries(mien_core INTERFACE mien_schedule)
target_link_libraries(mien_core INTERFACE mien_edit)
target_link_libraries(mien_core INTERFACE mien_blend)
target_link_libraries(mien_core INTERFACE mien_suggest)
target_link_libraries(mien_core INTERFACE mien_perform)
target_link_libraries(mien_core INTERFACE mien_batch)
target_link_libraries(mien_core INTERFACE mien_face)
target_link_libraries(mien_core INTERFACE mien_export)

add_subdirectory(app)
add_subdirectory(cli)
