mien_add_part(facs SOURCES
  action_unit.cpp
  au_frame.cpp
  facs_code.cpp
  facs_diagnostics.cpp
  DEPENDS mien_source)
