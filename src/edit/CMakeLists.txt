# Timeline edits made on a script's text (move, retime, intensity, insert, delete, duplicate,
# split), each changing only the emblem it is about, the undo history over texts, and suggestions
# as the blocks accepting them would make.
add_library(mien_edit STATIC
  edit_history.cpp
  script_edit.cpp
  suggested_blocks.cpp
)
target_include_directories(mien_edit PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_edit PUBLIC mien_schedule mien_script mien_lexicon mien_timing
                      mien_suggest mien_source PRIVATE mien_warnings)
