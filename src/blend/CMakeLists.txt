# The seed's AU Blender and AU Mixer as data (lexicon/rules/), sampling a Performance into the
# face's AuFrame, the exports of sampled tracks (OpenFace-style CSV, SVG plot), and captured AU
# tables (OpenFace, py-feat, mien's own CSV) read back as AU curves, and ARKit's 52 shapes in
# Live Link Face's CSV, written and read.
add_library(mien_blend STATIC
  au_blender.cpp
  arkit_json_take.cpp
  arkit_shapes.cpp
  au_capture.cpp
  au_mixer.cpp
  blend_rules.cpp
  csv_line.cpp
  live_link_csv.cpp
  openface_csv.cpp
  performance_sampler.cpp
  tracks_svg.cpp
)
target_include_directories(mien_blend PUBLIC ${MIEN_SOURCE_ROOT}/src)
target_link_libraries(mien_blend PUBLIC mien_schedule mien_lexicon mien_facs mien_source
                      PRIVATE mien_warnings)
