# Emblems -> expression instances on region tracks -> an immutable, sampled Performance; the
# seed's .anim formats and key-frame interpolation.
mien_add_part(schedule SOURCES
  animation_file.cpp
  animation_performance.cpp
  channel.cpp
  envelope.cpp
  file_tokens.cpp
  idle_life.cpp
  interpolation.cpp
  performance.cpp
  performance_summary.cpp
  random_sequence.cpp
  scheduler.cpp
  script_performance.cpp
  DEPENDS mien_timing mien_script mien_lexicon mien_facs mien_source)
