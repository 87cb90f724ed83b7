mien_add_tests(mien_cli_tests
  SOURCES arguments_test.cpp au_gallery_test.cpp manual_options_test.cpp option_table_test.cpp
          output_files_test.cpp verb_capture_test.cpp verb_export_test.cpp verb_suggest_test.cpp
          verb_rig_test.cpp verbs_test.cpp
  LIBS mien_cli)
# `mien face info` and faces with their own shapes (GLBs composed with tinygltf).
mien_add_tests(mien_face_verb_tests SOURCES face_verb_test.cpp ../face/gltf_face.cpp
  LIBS mien_cli mien_tinygltf)
# Some tests run the mien program itself (signals, kills, a full disk).
add_dependencies(mien_cli_tests mien)

# `mien render` needs the renderer (MIEN_BUILD_RENDERER).
if(MIEN_BUILD_RENDERER)
  mien_add_tests(mien_render_verb_tests
    SOURCES render_files_test.cpp same_performance_test.cpp still_files_test.cpp
            verb_batch_test.cpp verb_render_test.cpp
    LIBS mien_cli mien_graphics)
  add_dependencies(mien_render_verb_tests mien)

  # `mien batch --shard` under the schedulers people run it with (exit 77: skipped, with why).
  foreach(scheduler parallel slurm)
    add_test(NAME batch_${scheduler}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_${scheduler}.sh $<TARGET_FILE:mien>)
    set_tests_properties(batch_${scheduler} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                         ENVIRONMENT "NO_COLOR=1")
  endforeach()
endif()
