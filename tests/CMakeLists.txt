find_package(GTest REQUIRED)
include(GoogleTest)

# mien_add_tests(NAME SOURCES... LIBS...): one gtest program per part, mirroring src/.
# Tests find the repository and ../shared through these definitions; tests that need ../shared
# skip with a message when it is absent (a user's clone has none).
function(mien_add_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main mien_warnings)
  target_include_directories(${name} PRIVATE ${MIEN_SOURCE_ROOT}/tests)
  target_compile_definitions(${name} PRIVATE
    MIEN_SOURCE_DIR="${MIEN_SOURCE_ROOT}"
    MIEN_SHARED_DIR="${MIEN_SOURCE_ROOT}/../shared"
    MIEN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    MIEN_BINARY="$<TARGET_FILE:mien>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "NO_COLOR=1")
endfunction()

add_subdirectory(files)
add_subdirectory(source)
add_subdirectory(facs)
add_subdirectory(lexicon)
add_subdirectory(script)
add_subdirectory(bml)
add_subdirectory(timing)
add_subdirectory(schedule)
add_subdirectory(edit)
add_subdirectory(blend)
add_subdirectory(suggest)
add_subdirectory(perform)
add_subdirectory(batch)
add_subdirectory(speech)
add_subdirectory(face)
add_subdirectory(export)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(cli)

# Proves the headless core builds and links with the player left out, and that nothing in it
# includes or links GL, GLFW or ImGui.
add_test(NAME build_without_player
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_without_player/check.sh
          ${MIEN_SOURCE_ROOT} ${CMAKE_BINARY_DIR}/core-only)
set_tests_properties(build_without_player PROPERTIES TIMEOUT 1500)

# The code follows the committed .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT AND EXISTS ${MIEN_SOURCE_ROOT}/.git)
  add_test(NAME clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check.sh ${MIEN_SOURCE_ROOT})
endif()
