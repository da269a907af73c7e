# Shared build helpers for flange.

# Warnings for every flange target.
function(flange_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wconversion -Wno-sign-conversion)
  # GCC 12 at -O2 and above warns of overlapping copies inside libstdc++'s
  # operator+ of a literal and a string temporary (GCC bug 105329, a false
  # positive of its inlined string code): off for that compiler only
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(FLANGE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# flange_add_test(<name> SOURCES <files...> LIBS <targets...>)
# Builds one GoogleTest binary and registers its cases with CTest.
function(flange_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FLANGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLANGE_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/data/reference")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  flange_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "FLANGE_DATA_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
