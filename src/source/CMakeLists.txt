mien_add_part(source SOURCES
  ascii_case.cpp
  closest_names.cpp
  data_file.cpp
  diagnostic.cpp
  input_file.cpp
  json_string.cpp
  line_words.cpp
  path_policy.cpp
  source_file.cpp
  utf16.cpp
  utf8.cpp
  xml_escape.cpp
  DEPENDS mien_files)
