lamas_add_library(NAME core
  SRCS error.cpp markov_game.cpp sha256.cpp
  DEPS Threads::Threads)
