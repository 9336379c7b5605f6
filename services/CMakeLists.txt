if(LAMAS_WITH_DDS)
  # The networked components live in common/net but need the DDS layer, so
  # they are added here, beside the executables that use them.
  add_subdirectory(${PROJECT_SOURCE_DIR}/common/protocol ${CMAKE_BINARY_DIR}/common/protocol)
  add_subdirectory(${PROJECT_SOURCE_DIR}/common/sim ${CMAKE_BINARY_DIR}/common/sim)
  add_subdirectory(${PROJECT_SOURCE_DIR}/common/net ${CMAKE_BINARY_DIR}/common/net)
endif()
add_subdirectory(lamas)
if(LAMAS_WITH_DDS)
  add_subdirectory(referee)
  add_subdirectory(store)
  add_subdirectory(agent)
  add_subdirectory(walker)
endif()
