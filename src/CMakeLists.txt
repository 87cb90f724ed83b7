# Parts in data-flow order: a part links only parts listed above it.
add_subdirectory(source)
add_subdirectory(facs)
add_subdirectory(lexicon)
add_subdirectory(script)
add_subdirectory(speech)
add_subdirectory(timing)
add_subdirectory(schedule)
add_subdirectory(blend)
add_subdirectory(face)
add_subdirectory(export)
add_subdirectory(render)

# The headless core: everything from parsing to mesh deformation. It must never pull in GL,
# GLFW or ImGui; tests/build_without_player proves it.
add_library(mien_core INTERFACE)
target_link_libraries(mien_core INTERFACE mien_source mien_facs)
target_link_libraries(mien_core INTERFACE mien_lexicon)
target_link_libraries(mien_core INTERFACE mien_script)
target_link_libraries(mien_core INTERFACE mien_speech)
target_link_libraries(mien_core INTERFACE mien_timing)
target_link_libraries(mien_core INTERFACE mien_schedule)
target_link_libraries(mien_core INTERFACE mien_blend)
target_link_libraries(mien_core INTERFACE mien_face)
target_link_libraries(mien_core INTERFACE mien_export)

add_subdirectory(app)
add_subdirectory(cli)
