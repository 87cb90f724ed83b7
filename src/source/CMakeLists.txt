add_library(mien_source STATIC
  ascii_case.cpp
  closest_names.cpp
  data_file.cpp
  diagnostic.cpp
  input_file.cpp
  line_words.cpp
  path_policy.cpp
  source_file.cpp
  utf16.cpp
  utf8.cpp
  xml_escape.cpp
)
target_include_directories(mien_source PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_source PUBLIC mien_files PRIVATE mien_warnings)
