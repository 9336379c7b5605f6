lamas_add_test(NAME algorithms_test
  SRCS la_learner_test.cpp la_learner_reference_test.cpp la_learner_threads_test.cpp outcome_cache_test.cpp
  DEPS lamas::algorithms lamas::games)
target_compile_definitions(algorithms_test PRIVATE LAMAS_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
