add_executable(lamas-referee main.cpp)
lamas_target_defaults(lamas-referee)
target_link_libraries(lamas-referee PRIVATE lamas::net lamas_cli)
