find_package(benchmark REQUIRED)

# mien_add_benchmark(NAME SOURCES... LIBS...): Google Benchmark programs, built with the same
# flags as mien and never run by ctest; docs/performance.md records their figures.
function(mien_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark mien_warnings)
  target_compile_definitions(${name} PRIVATE
    MIEN_SOURCE_DIR="${MIEN_SOURCE_ROOT}"
    MIEN_SHARED_DIR="${MIEN_SOURCE_ROOT}/../shared")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

mien_add_benchmark(bench_facs SOURCES bench_facs.cpp LIBS mien_facs)
mien_add_benchmark(bench_deform SOURCES bench_deform.cpp ${MIEN_SOURCE_ROOT}/tests/face/ict_head.cpp LIBS mien_face)
target_include_directories(bench_deform PRIVATE ${MIEN_SOURCE_ROOT}/tests)
mien_add_benchmark(bench_rig_fit SOURCES bench_rig_fit.cpp ${MIEN_SOURCE_ROOT}/tests/face/ict_head.cpp LIBS mien_face)
target_include_directories(bench_rig_fit PRIVATE ${MIEN_SOURCE_ROOT}/tests)
mien_add_benchmark(bench_parse SOURCES bench_parse.cpp LIBS mien_script)
mien_add_benchmark(bench_schedule SOURCES bench_schedule.cpp LIBS mien_blend)
mien_add_benchmark(bench_speech SOURCES bench_speech.cpp LIBS mien_perform)
if(TARGET mien_render)
  mien_add_benchmark(bench_frame SOURCES bench_frame.cpp LIBS mien_render)
endif()
mien_add_benchmark(bench_export SOURCES bench_export.cpp LIBS mien_export mien_perform)
# A face driven by its own shapes: ICT's neutral and shapes as a GLB composed with tinygltf.
mien_add_benchmark(bench_own_shapes SOURCES bench_own_shapes.cpp ${MIEN_SOURCE_ROOT}/tests/face/gltf_face.cpp
  LIBS mien_face mien_blend mien_tinygltf)
target_include_directories(bench_own_shapes PRIVATE ${MIEN_SOURCE_ROOT}/tests)
mien_add_benchmark(bench_suggested_blocks SOURCES bench_suggested_blocks.cpp LIBS mien_edit mien_blend)
# A frame of ICT driven by its own shapes, deformed and drawn offscreen at 1280x720.
if(TARGET mien_render)
  mien_add_benchmark(bench_own_shapes_render SOURCES bench_own_shapes_render.cpp
    ${MIEN_SOURCE_ROOT}/tests/face/gltf_face.cpp LIBS mien_render mien_face mien_tinygltf)
  target_include_directories(bench_own_shapes_render PRIVATE ${MIEN_SOURCE_ROOT}/tests)
endif()
