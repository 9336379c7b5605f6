add_executable(lamas-store main.cpp)
lamas_target_defaults(lamas-store)
target_link_libraries(lamas-store PRIVATE lamas::net)
