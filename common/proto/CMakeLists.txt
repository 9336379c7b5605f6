# Generated protobuf code goes to the build tree only.
set(LAMAS_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${LAMAS_PROTO_OUT}/common/proto)
set(LAMAS_PROTOS markov_game checkpoint)
set(LAMAS_PROTO_SRCS "")
foreach(name ${LAMAS_PROTOS})
  set(src ${LAMAS_PROTO_OUT}/common/proto/${name}.pb.cc)
  set(hdr ${LAMAS_PROTO_OUT}/common/proto/${name}.pb.h)
  add_custom_command(
    OUTPUT ${src} ${hdr}
    COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR} --cpp_out=${LAMAS_PROTO_OUT}
            ${CMAKE_CURRENT_SOURCE_DIR}/${name}.proto
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.proto
    VERBATIM)
  list(APPEND LAMAS_PROTO_SRCS ${src})
endforeach()
add_library(lamas_proto STATIC ${LAMAS_PROTO_SRCS})
add_library(lamas::proto ALIAS lamas_proto)
target_include_directories(lamas_proto PUBLIC ${LAMAS_PROTO_OUT})
target_link_libraries(lamas_proto PUBLIC protobuf::libprotobuf)
