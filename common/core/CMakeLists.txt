lamas_add_library(NAME core
  SRCS error.cpp markov_game.cpp sha256.cpp number_text.cpp thread_team.cpp
  DEPS Threads::Threads)
