# Words -> times. The rate model lives here; synthesis and alignment timings join it later, all
# producing the same Timeline.
mien_add_part(timing SOURCES
  rate_model.cpp
  number_words.cpp
  recorded_speech.cpp
  speech_timing.cpp
  speech_text.cpp
  syllables.cpp
  timeline.cpp
  DEPENDS mien_source mien_speech)
