find_package(PkgConfig REQUIRED)
pkg_check_modules(ESPEAK_NG REQUIRED IMPORTED_TARGET espeak-ng)

# Speech in: espeak-ng synthesis with its events, recorded audio (WAVE) and the alignments that
# time it (Praat TextGrid, SubRip, WebVTT).
add_library(mien_speech STATIC
  aligner_labels.cpp
  espeak_synthesizer.cpp
  lip_sync.cpp
  synthesized_speech.cpp
  viseme_table.cpp
  subtitles.cpp
  text_grid.cpp
  wav_file.cpp
)
target_include_directories(mien_speech PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_speech PUBLIC mien_source mien_facs PRIVATE PkgConfig::ESPEAK_NG mien_warnings)
