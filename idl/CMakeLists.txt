# The wire types: fastddsgen generates C++ from the IDL at build time into the
# build tree (never the source tree); target lamas::idl.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(LAMAS_IDL_FILES lamas_wire.idl lamas_bench.idl)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated_dir})

set(generated_sources)
foreach(idl IN LISTS LAMAS_IDL_FILES)
  get_filename_component(stem ${idl} NAME_WE)
  set(outputs
    ${generated_dir}/${stem}.cxx ${generated_dir}/${stem}.h
    ${generated_dir}/${stem}PubSubTypes.cxx ${generated_dir}/${stem}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -replace -d ${generated_dir} ${CMAKE_CURRENT_SOURCE_DIR}/${idl}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${idl}
    COMMENT "fastddsgen ${idl}"
    VERBATIM)
  list(APPEND generated_sources ${outputs})
endforeach()

# Plain add_library: the generated code is not held to lamas' warning set.
add_library(lamas_idl STATIC ${generated_sources})
add_library(lamas::idl ALIAS lamas_idl)
target_include_directories(lamas_idl SYSTEM PUBLIC ${generated_dir})
target_link_libraries(lamas_idl PUBLIC fastrtps fastcdr)
set_target_properties(lamas_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
