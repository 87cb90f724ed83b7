# Timeline edits made on a script's text (move, retime, intensity, insert, delete, duplicate,
# split), each changing only the emblem it is about, the undo history over texts, and suggestions
# as the blocks accepting them would make.
mien_add_part(edit SOURCES
  edit_history.cpp
  script_edit.cpp
  suggested_blocks.cpp
  DEPENDS mien_schedule mien_script mien_lexicon mien_timing mien_suggest mien_source)
