# Stimulus sets (`mien batch`): the manifest's rows, the shards of it, and the AU sidecar written
# beside each output. Headless: rendering them is the command line's.
mien_add_part(batch SOURCES
  manifest_records.cpp
  shard.cpp
  stimulus_frames.cpp
  stimulus_manifest.cpp
  DEPENDS mien_lexicon mien_schedule mien_facs mien_source)
