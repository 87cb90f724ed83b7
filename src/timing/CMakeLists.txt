# Words -> times. The rate model lives here; synthesis and alignment timings join it later, all
# producing the same Timeline.
add_library(mien_timing STATIC
  rate_model.cpp
  number_words.cpp
  recorded_speech.cpp
  speech_timing.cpp
  speech_text.cpp
  syllables.cpp
  timeline.cpp
)
target_include_directories(mien_timing PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_timing PUBLIC mien_source mien_speech PRIVATE mien_warnings)
