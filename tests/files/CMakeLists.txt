mien_add_tests(mien_files_tests
  SOURCES output_file_test.cpp temporary_file_test.cpp
  LIBS mien_files)
