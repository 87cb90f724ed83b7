mien_add_tests(mien_edit_tests
  SOURCES edit_history_test.cpp script_edit_test.cpp suggested_blocks_test.cpp
          timeline_edit_properties_test.cpp
  LIBS mien_edit mien_perform)
