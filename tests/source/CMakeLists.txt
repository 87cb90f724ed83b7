mien_add_tests(mien_source_tests
  SOURCES ascii_case_test.cpp closest_names_test.cpp data_file_test.cpp diagnostic_test.cpp input_file_test.cpp json_string_test.cpp path_policy_test.cpp
          source_file_test.cpp
  LIBS mien_source)
