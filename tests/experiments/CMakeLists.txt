lamas_add_test(NAME experiments_test SRCS train_runner_test.cpp table_hash_pin_test.cpp DEPS lamas::experiments)
target_compile_definitions(experiments_test PRIVATE LAMAS_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
