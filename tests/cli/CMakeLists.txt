mien_add_tests(mien_cli_tests
  SOURCES arguments_test.cpp au_gallery_test.cpp verb_export_test.cpp verbs_test.cpp
  LIBS mien_cli)

# `mien render` needs the renderer, which only exists with the player.
if(MIEN_BUILD_PLAYER)
  mien_add_tests(mien_render_verb_tests
    SOURCES verb_render_test.cpp
    LIBS mien_cli mien_graphics)
endif()
