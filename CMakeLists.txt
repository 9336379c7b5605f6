cmake_minimum_required(VERSION 3.25)
project(lamas VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LAMAS_WITH_DDS "Build the networked system over Fast DDS" ON)
# Eclipse Cyclone DDS (Debian's cyclonedds-dev, cyclonedds-tools) for the
# interop tests (tests/interop): ON when its idlc and CMake package are found.
find_package(CycloneDDS CONFIG QUIET)
find_program(LAMAS_IDLC idlc)
if(CycloneDDS_FOUND AND LAMAS_IDLC)
  set(lamas_cyclone_default ON)
else()
  set(lamas_cyclone_default OFF)
endif()
option(LAMAS_WITH_CYCLONE "Build the Cyclone DDS interop tests (needs LAMAS_WITH_DDS)" ${lamas_cyclone_default})
if(LAMAS_WITH_CYCLONE AND NOT (CycloneDDS_FOUND AND LAMAS_IDLC))
  message(FATAL_ERROR "LAMAS_WITH_CYCLONE needs Cyclone DDS: apt-get install cyclonedds-dev cyclonedds-tools")
endif()
# ON: AddressSanitizer and UndefinedBehaviorSanitizer; thread: ThreadSanitizer.
set(LAMAS_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON (address and undefined) or thread")
if(LAMAS_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(LAMAS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(LAMAS_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; see scripts/fuzz.sh)" OFF)
if(LAMAS_FUZZ)
  # libFuzzer's coverage instrumentation in every library the targets link.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(Protobuf REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# The services' Prometheus endpoints (common/net/metrics_endpoint.hpp): Debian's prometheus-cpp-dev.
if(LAMAS_WITH_DDS)
  find_package(prometheus-cpp CONFIG REQUIRED)
endif()

# Warnings are a per-target property, never a global flag. -ffp-contract=off: no fused
# multiply-add where the source has a product and a sum, on any target, so every host computes
# the same doubles (common/automata/portable_math.hpp).
function(lamas_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -ffp-contract=off)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

# lamas_add_library(NAME <name> SRCS ... DEPS ...): one library per area, alias lamas::<name>.
function(lamas_add_library)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;DEPS" ${ARGN})
  add_library(lamas_${ARG_NAME} STATIC ${ARG_SRCS})
  add_library(lamas::${ARG_NAME} ALIAS lamas_${ARG_NAME})
  lamas_target_defaults(lamas_${ARG_NAME})
  target_link_libraries(lamas_${ARG_NAME} PUBLIC ${ARG_DEPS})
endfunction()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

enable_testing()
include(GoogleTest)

# lamas_add_test(NAME <name> SRCS ... DEPS ... [LABELS ...]): a gtest binary, each TEST a ctest case.
function(lamas_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;DEPS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS})
  lamas_target_defaults(${ARG_NAME})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${ARG_NAME} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(common)
if(LAMAS_WITH_DDS)
  add_subdirectory(idl)
endif()
add_subdirectory(services)
add_subdirectory(tests)

# cmake --install and CPack (cmake/install.cmake).
include(cmake/install.cmake)
