mien_add_tests(mien_schedule_tests
  SOURCES animation_file_test.cpp animation_performance_test.cpp envelope_test.cpp
          idle_life_test.cpp interpolation_test.cpp performance_test.cpp scheduler_test.cpp
          schedule_golden_test.cpp
  LIBS mien_schedule)
# The repeated-runs test compares with runs of the mien program.
add_dependencies(mien_schedule_tests mien)
