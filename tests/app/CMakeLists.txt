if(NOT MIEN_BUILD_PLAYER)
  return()
endif()
mien_add_tests(mien_app_tests
  SOURCES audio_player_test.cpp player_session_test.cpp player_window_test.cpp
          script_edits_test.cpp
  LIBS mien_app mien_cli)
