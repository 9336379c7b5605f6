add_executable(lamas-agent main.cpp)
lamas_target_defaults(lamas-agent)
target_link_libraries(lamas-agent PRIVATE lamas::net)
