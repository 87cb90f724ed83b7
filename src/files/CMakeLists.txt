# What mien promises about files: outputs written to a temporary file beside them and renamed
# (never half a file, never over an input of the run or a device), temporary files removed on
# SIGINT/SIGTERM and swept by a later run after a kill. The lowest part: every part that reads
# or writes a file can use it.
add_library(mien_files STATIC
  file_kind.cpp
  file_stamp.cpp
  output_file.cpp
  run_inputs.cpp
  temporary_file.cpp
)
target_include_directories(mien_files PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_files PRIVATE mien_warnings)
