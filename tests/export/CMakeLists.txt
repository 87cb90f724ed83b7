mien_add_tests(mien_export_tests
  SOURCES au_morph_targets_test.cpp weight_track_test.cpp glb_file_test.cpp
          own_shape_targets_test.cpp ../face/gltf_face.cpp
  LIBS mien_export mien_face mien_tinygltf)

# ICT FaceKit as a GLB with its own shapes, composed at test time for the Node check below.
find_package(glm REQUIRED)
add_executable(compose_ict_glb compose_ict_glb.cpp ../face/gltf_face.cpp)
target_include_directories(compose_ict_glb PRIVATE ${MIEN_SOURCE_ROOT}/tests ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(compose_ict_glb PRIVATE glm::glm mien_tinygltf mien_warnings)

# The GLB as other programs see it: the Khronos glTF-Validator and three.js, in Node (npm ci into
# the build folder). Skipped, with a message, only where node or npm are missing.
add_test(NAME export_glb_in_node
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_in_node.sh $<TARGET_FILE:mien> ${MIEN_SOURCE_ROOT}
          ${CMAKE_CURRENT_BINARY_DIR}/node $<TARGET_FILE:compose_ict_glb>)
set_tests_properties(export_glb_in_node PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                     ENVIRONMENT "NO_COLOR=1")

# tinygltf's calls reach mien's own copy, never libdraco's (src/face/tinygltf_implementation.cpp).
add_test(NAME export_tinygltf_binding
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tinygltf_binding.sh $<TARGET_FILE:mien> ${MIEN_SOURCE_ROOT}
          ${CMAKE_CURRENT_BINARY_DIR}/tinygltf_binding ${MIEN_TINYGLTF_HIDDEN})
set_tests_properties(export_tinygltf_binding PROPERTIES TIMEOUT 300 ENVIRONMENT "NO_COLOR=1")
