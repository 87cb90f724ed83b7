# libFuzzer targets, one per reader of input mien does not control (docs/fuzzing.md). Built only
# with -DMIEN_FUZZ=ON and clang (CMakeLists.txt adds -fsanitize=fuzzer-no-link,address,undefined
# to everything, so the readers are instrumented; the targets link libFuzzer's main).
#
# Each target is also a ctest test, `fuzz_smoke_<name>`: its committed regressions once, then a
# bounded run (MIEN_FUZZ_SMOKE_SECONDS) from the seed corpus, which `scripts/dev sanitize` runs.
#
# mien_add_fuzzer(NAME LIBS... [SEEDS globs...] [DICT file] [MAX_LEN bytes] [SHARED dir])
#   SEEDS are globs relative to the repository: the tests' own files and mien's data. Files under
#   tests/fuzz/seeds/NAME/ are always added (inputs the tests write inline). SHARED names a folder
#   of ../shared/data that run.sh adds at run time when it is there (never copied).
#
# A new reader gets its target here: when the glTF mapping files or any other format arrive,
# add fuzz_<reader>.cpp calling the real reader on the bytes, its seeds and dictionary, and a
# line below; docs/fuzzing.md lists the targets and their long-run figures.
set(MIEN_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in the smoke test")
# CI's smoke run instead: this many inputs a target from a fixed random seed, so that the run is
# the same on every machine (a new crash is found by the long runs, by hand, not by chance in
# CI). Empty: MIEN_FUZZ_SMOKE_SECONDS of fuzzing from a random seed.
set(MIEN_FUZZ_SMOKE_RUNS "" CACHE STRING "Inputs each fuzz target runs in the smoke test, seed 1")

add_custom_target(mien_fuzzers)

function(mien_add_fuzzer name)
  cmake_parse_arguments(ARG "" "DICT;MAX_LEN;SHARED" "LIBS;SEEDS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS} mien_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE MIEN_SOURCE_DIR="${MIEN_SOURCE_ROOT}")
  add_dependencies(mien_fuzzers fuzz_${name})

  set(seeds "")
  foreach(glob IN LISTS ARG_SEEDS ITEMS tests/fuzz/seeds/${name}/*)
    file(GLOB_RECURSE found LIST_DIRECTORIES false "${MIEN_SOURCE_ROOT}/${glob}")
    list(APPEND seeds ${found})
  endforeach()
  list(REMOVE_DUPLICATES seeds)
  list(LENGTH seeds seed_count)
  if(seed_count EQUAL 0)
    message(FATAL_ERROR "fuzz target ${name} has no seed files")
  endif()
  string(REPLACE ";" "\n" seed_lines "${seeds}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.seeds "${seed_lines}\n")

  set(dict "")
  if(ARG_DICT)
    set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/${ARG_DICT})
  endif()
  set(max_len "${ARG_MAX_LEN}")
  if(NOT max_len)
    set(max_len 8192)
  endif()
  if(MIEN_FUZZ_SMOKE_RUNS)
    set(smoke_length --runs ${MIEN_FUZZ_SMOKE_RUNS} --seed 1)
  else()
    set(smoke_length --seconds ${MIEN_FUZZ_SMOKE_SECONDS})
  endif()
  add_test(NAME fuzz_smoke_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh
            --binary $<TARGET_FILE:fuzz_${name}> --name ${name}
            --seeds ${CMAKE_CURRENT_BINARY_DIR}/${name}.seeds --dict "${dict}" --max-len ${max_len}
            --shared "${ARG_SHARED}"
            --work ${CMAKE_CURRENT_BINARY_DIR}/smoke/${name}
            ${smoke_length})
  set_tests_properties(fuzz_smoke_${name} PROPERTIES TIMEOUT 600 LABELS fuzz)
endfunction()

# The script language.
set(script_seeds scripts/*.mien tests/*.mien)
mien_add_fuzzer(script_parse LIBS mien_script SEEDS ${script_seeds} DICT script.dict)
mien_add_fuzzer(script_check LIBS mien_script mien_lexicon SEEDS ${script_seeds} DICT script.dict)
mien_add_fuzzer(script_performance LIBS mien_blend mien_schedule SEEDS ${script_seeds}
                DICT script.dict)
mien_add_fuzzer(facs_code LIBS mien_facs SEEDS tests/fuzz/seeds/facs_code/*)
# mien suggest: its rule files, and --apply's promise that a script that checks still does.
mien_add_fuzzer(suggestion_rules LIBS mien_suggest
                SEEDS lexicon/rules/suggest.rules lexicon/rules/emotive.words)
mien_add_fuzzer(suggest LIBS mien_suggest SEEDS ${script_seeds} DICT script.dict)

# The dictionary and the data beside it.
mien_add_fuzzer(lexicon_entry LIBS mien_lexicon SEEDS lexicon/*.exp tests/*.exp
                DICT lexicon_entry.dict)
mien_add_fuzzer(blend_rules LIBS mien_blend SEEDS lexicon/rules/*.rules DICT blend_rules.dict)
mien_add_fuzzer(viseme_table LIBS mien_speech SEEDS lexicon/speech/visemes.txt
                DICT viseme_table.dict)

# The seed's animation files.
mien_add_fuzzer(animation LIBS mien_schedule SEEDS tests/*.anim DICT animation.dict)
mien_add_fuzzer(animation_performance LIBS mien_blend mien_schedule SEEDS tests/*.anim
                DICT animation.dict)

# Faces: the rig and a model's landmarks.
mien_add_fuzzer(rig_data LIBS mien_face SEEDS assets/rig/*.txt DICT rig_data.dict MAX_LEN 32768)
mien_add_fuzzer(landmark_file LIBS mien_face DICT landmark_file.dict)

# Recorded speech: its audio and the alignments that time it.
mien_add_fuzzer(text_grid LIBS mien_speech SEEDS tests/*.TextGrid DICT text_grid.dict SHARED textgrid)
mien_add_fuzzer(subtitles LIBS mien_speech DICT subtitles.dict)
mien_add_fuzzer(wav LIBS mien_speech SEEDS tests/*.wav DICT wav.dict MAX_LEN 4096)

# Exports read back: mien's AU track CSV and OpenFace's.
mien_add_fuzzer(csv_table LIBS mien_blend SHARED openface MAX_LEN 65536)
mien_add_fuzzer(au_capture LIBS mien_blend mien_schedule DICT au_capture.dict SHARED openface
                MAX_LEN 65536)
# Live Link Face takes, and their weights turned back into AUs through the ARKit mapping.
mien_add_fuzzer(live_link_csv LIBS mien_perform SEEDS tests/blend/takes/*.csv DICT live_link_csv.dict
                MAX_LEN 65536)

# BML: the XML reader, and the realiser with the check of the script it makes.
mien_add_fuzzer(xml_read LIBS mien_bml DICT xml.dict SHARED bml)
mien_add_fuzzer(bml_realise LIBS mien_bml mien_lexicon DICT xml.dict SHARED bml)
