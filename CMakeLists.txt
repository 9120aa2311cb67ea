cmake_minimum_required(VERSION 3.25)
project(Controller VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CTL_FUZZ "Build the libFuzzer target (needs clang)" OFF)
option(CTL_SANITIZE "Build everything with AddressSanitizer and UBSan (scripts/sanitize)" OFF)
if(CTL_SANITIZE)
  # Every target, the generated parser included; a report stops the program (halt_on_error
  # for UBSan), so a test that triggers one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(antlr4-runtime 4.9 REQUIRED CONFIG)
find_package(glm REQUIRED CONFIG)
find_package(embree 3 REQUIRED CONFIG)
find_package(OpenImageIO REQUIRED CONFIG)
# Debian's OpenImageIO config names /usr/include/opencv4 even when OpenCV's
# headers are not installed; we use no OpenCV API, so drop the missing path.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_inc EXCLUDE REGEX "opencv")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
# PNG frames are read and written with libpng directly (runtime/image/png_codec.h).
find_package(PNG REQUIRED)
find_package(TBB REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(GTest REQUIRED CONFIG)
find_package(benchmark CONFIG)
# mimalloc replaces malloc in every program built here: a large script's parse makes
# millions of small allocations from two threads (compiler/syntax/parse.cpp), where glibc's
# per-thread arenas spent more time consolidating than parsing (bench/bench_check: 2.3x the
# CPU). Not under the sanitizers, which replace malloc themselves.
add_library(ctl_allocator INTERFACE)
if(NOT CTL_SANITIZE AND NOT CTL_FUZZ)
  find_package(mimalloc 2 REQUIRED CONFIG)
  target_link_libraries(ctl_allocator INTERFACE mimalloc)
  target_compile_definitions(ctl_allocator INTERFACE CTL_MIMALLOC)
endif()
# Frame content hashes (runtime/output/render_job.h): Debian's libxxhash-dev has no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

# -Wno-restrict: GCC 12 false positive in std::string (GCC bug 105329).
set(CTL_WARNINGS -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# ---------------------------------------------------------------- grammar
# The parser is generated at build time from grammar/Ctl.g4 by Debian's
# /usr/bin/antlr4 (4.7.2); its C++ output builds against the 4.9 runtime.
set(CTL_GRAMMAR ${CMAKE_SOURCE_DIR}/grammar/Ctl.g4)
set(CTL_GEN_DIR ${CMAKE_BINARY_DIR}/generated/grammar)
set(CTL_GEN_SOURCES ${CTL_GEN_DIR}/CtlLexer.cpp ${CTL_GEN_DIR}/CtlParser.cpp)
find_program(ANTLR4_TOOL antlr4 PATHS /usr/bin REQUIRED)
add_custom_command(
  OUTPUT ${CTL_GEN_SOURCES} ${CTL_GEN_DIR}/CtlLexer.h ${CTL_GEN_DIR}/CtlParser.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CTL_GEN_DIR}
  COMMAND ${ANTLR4_TOOL} -Dlanguage=Cpp -no-listener -no-visitor -package ctlgen
          -o ${CTL_GEN_DIR} -Xexact-output-dir ${CTL_GRAMMAR}
  DEPENDS ${CTL_GRAMMAR}
  COMMENT "Generating the parser from grammar/Ctl.g4")
add_library(ctl_grammar STATIC ${CTL_GEN_SOURCES})
target_include_directories(ctl_grammar SYSTEM PUBLIC ${CTL_GEN_DIR} /usr/include/antlr4-runtime)
target_link_libraries(ctl_grammar PUBLIC antlr4_shared)
target_compile_options(ctl_grammar PRIVATE -w)  # generated code only
# The 4.7.2 tool writes u8"" literals, which are char8_t in C++20.
set_target_properties(ctl_grammar PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_STANDARD 17)

# ---------------------------------------------------------------- libraries
# The pipeline in layers, each its own static library linked only to the layers
# below it, so the linker enforces the layering:
#   base (files read and written, integers, UTF-8), under every other layer
#   table (the seam)                       compiler/syntax  compiler/motion
#   runtime/image → runtime/trace          compiler/sema (syntax, motion)
#   → runtime/wire → runtime/output        compiler/plan (sema, table)
#                                          lsp (plan: the language server)
# The runtime links no compiler library. Each folder's CMakeLists.txt lists its
# sources and its test binary (foo_test.cpp beside foo.cpp, one binary per library).
include(GoogleTest)
enable_testing()

# ctl_library(NAME SOURCES … [PUBLIC …] [PRIVATE …])
function(ctl_library name)
  cmake_parse_arguments(A "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${A_PUBLIC} PRIVATE ${A_PRIVATE})
  target_compile_options(${name} PRIVATE ${CTL_WARNINGS})
endfunction()

# ctl_test(NAME SOURCES … LINKS …): one GoogleTest binary; ctest lists each test by name.
function(ctl_test name)
  cmake_parse_arguments(A "" "" "SOURCES;LINKS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LINKS} GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${CTL_WARNINGS})
  target_compile_definitions(${name} PRIVATE CTL_TEST_DATA="${CMAKE_SOURCE_DIR}/tests")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(base)
add_subdirectory(table)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(live)
add_subdirectory(lsp)
add_subdirectory(cli)
add_subdirectory(editors)
# The sanitizer build (scripts/sanitize) runs no export test (CGAL is slow under ASan), so
# its CSG mesher, CGAL's templates, is compiled at -O0: 65 CPU s instead of 193 at -O1,
# the longest unit of that build, still instrumented.
if(CTL_SANITIZE)
  set_property(SOURCE runtime/export/solid_mesh.cpp DIRECTORY runtime/export APPEND
               PROPERTY COMPILE_OPTIONS -O0)
endif()

# ---------------------------------------------------------------- clang, fuzzing
# Clang rejects one header of Debian's ANTLR 4.9 runtime (misc/InterpreterDataReader.h,
# unused here): a copy of antlr4-runtime.h without it comes first on the include path.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  file(READ /usr/include/antlr4-runtime/antlr4-runtime.h _antlr_h)
  string(REPLACE "#include \"misc/InterpreterDataReader.h\"" "" _antlr_h "${_antlr_h}")
  file(WRITE ${CMAKE_BINARY_DIR}/clang-include/antlr4-runtime.h.in "${_antlr_h}")
  configure_file(${CMAKE_BINARY_DIR}/clang-include/antlr4-runtime.h.in
                 ${CMAKE_BINARY_DIR}/clang-include/antlr4-runtime.h COPYONLY)
  target_include_directories(ctl_grammar SYSTEM BEFORE PUBLIC ${CMAKE_BINARY_DIR}/clang-include)
endif()
# -DCTL_FUZZ=ON (clang only): the readers' libraries are instrumented for libFuzzer and
# the sanitizers; tests/fuzz/ links the fuzz targets. scripts/configure-sanitized makes
# one clang build with CTL_FUZZ and CTL_SANITIZE both on, which tests/fuzz/smoke.sh,
# tests/fuzz/campaign.sh and scripts/sanitize share.
if(CTL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CTL_FUZZ needs clang: configure with CC=clang-14 CXX=clang++-14")
  endif()
  set(CTL_FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  foreach(lib ctl_base ctl_table ctl_grammar ctl_syntax ctl_motion ctl_sema ctl_plan ctl_image)
    target_compile_options(${lib} PRIVATE ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer-no-link)
    target_link_options(${lib} INTERFACE ${CTL_FUZZ_SANITIZE})
  endforeach()
endif()

# ---------------------------------------------------------------- tests
if(EXISTS ${CMAKE_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt AND benchmark_FOUND)
  add_subdirectory(bench)
endif()
