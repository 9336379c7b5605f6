add_executable(lamas-walker main.cpp)
lamas_target_defaults(lamas-walker)
target_link_libraries(lamas-walker PRIVATE lamas::net)
