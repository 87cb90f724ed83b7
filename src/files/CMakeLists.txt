# What mien promises about files: outputs written to a temporary file beside them and renamed
# (never half a file, never over an input of the run or a device), temporary files removed on
# SIGINT/SIGTERM and swept by a later run after a kill. The lowest part: every part that reads
# or writes a file can use it.
mien_add_part(files SOURCES
  file_kind.cpp
  file_stamp.cpp
  output_file.cpp
  run_inputs.cpp
  temporary_file.cpp)
