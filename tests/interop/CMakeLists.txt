# Another DDS vendor on a lamas run (label interop, issue 10 item 7): Cyclone
# DDS's idlc generates C types from idl/lamas_wire.idl into the build tree, and
# cyclone_peer (a plain Cyclone participant) watches a `lamas launch` run and
# injects wrong-run batches. Configured with deploy/interop/cyclonedds-loopback.xml.
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated_dir})
set(wire_idl ${PROJECT_SOURCE_DIR}/idl/lamas_wire.idl)
add_custom_command(
  OUTPUT ${generated_dir}/lamas_wire.c ${generated_dir}/lamas_wire.h
  COMMAND ${LAMAS_IDLC} -x final -o ${generated_dir} ${wire_idl}
  DEPENDS ${wire_idl}
  COMMENT "idlc (Cyclone DDS) lamas_wire.idl"
  VERBATIM)

add_executable(cyclone_peer cyclone_peer.c ${generated_dir}/lamas_wire.c)
set_target_properties(cyclone_peer PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_include_directories(cyclone_peer PRIVATE ${generated_dir})
target_compile_options(cyclone_peer PRIVATE -Wall -Wextra)
target_link_libraries(cyclone_peer PRIVATE CycloneDDS::ddsc m)

lamas_add_test(NAME interop_test
  SRCS interop_test.cpp
  DEPS lamas::test_support lamas_dds_test_support
  LABELS interop)
add_dependencies(interop_test cyclone_peer lamas lamas-store lamas-referee lamas-agent lamas-walker)
target_compile_definitions(interop_test PRIVATE
  LAMAS_BIN_DIR="$<TARGET_FILE_DIR:lamas>"
  LAMAS_CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>"
  LAMAS_CYCLONE_CONFIG="${PROJECT_SOURCE_DIR}/deploy/interop/cyclonedds-loopback.xml")
