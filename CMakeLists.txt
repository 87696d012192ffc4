cmake_minimum_required(VERSION 3.20)
project(recurve LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(RECURVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RECURVE_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang; implies sanitizers)" OFF)
if(RECURVE_FUZZ)
  set(RECURVE_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(RECURVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors in CI, so a warning cannot slip in unnoticed; locally they stay warnings.
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "")
  set(RECURVE_WERROR_DEFAULT ON)
else()
  set(RECURVE_WERROR_DEFAULT OFF)
endif()
option(RECURVE_WERROR "Treat warnings as errors in the project's own targets"
       ${RECURVE_WERROR_DEFAULT})

set(RECURVE_SRC ${CMAKE_SOURCE_DIR}/cpp/src)

# The project's own targets: warnings on, in the native and the wasm build alike (CGAL's
# and Boost's headers are system includes, whose warnings are not ours), cpp/src as a
# private include root.
function(recurve_target target)
  target_include_directories(${target} PRIVATE ${RECURVE_SRC})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(RECURVE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(recurve_sources var)
  set(files)
  foreach(dir ${ARGN})
    file(GLOB found CONFIGURE_DEPENDS ${RECURVE_SRC}/${dir}/*.cpp)
    list(APPEND files ${found})
  endforeach()
  set(${var} ${files} PARENT_SCOPE)
endfunction()

# recurve_core: the triangulation, every algorithm, the incremental session and file
# formats; what reconstruct() needs.
recurve_sources(RECURVE_CORE_SOURCES core algorithms algorithms/sig session io)
add_library(recurve_core STATIC ${RECURVE_CORE_SOURCES})
target_include_directories(recurve_core PUBLIC ${CMAKE_SOURCE_DIR}/cpp/include)
recurve_target(recurve_core)

# recurve_eval: ground-truth datasets, metrics, evaluation and benchmarks, on the core.
recurve_sources(RECURVE_EVAL_SOURCES eval bench)
add_library(recurve_eval STATIC ${RECURVE_EVAL_SOURCES})
target_link_libraries(recurve_eval PUBLIC recurve_core)
recurve_target(recurve_eval)

if(EMSCRIPTEN)
  # Debian's CGAL and Boost live in /usr/include, which must not be on em++'s path
  # (it would pull in the host's libc headers). Expose only those two trees.
  set(RECURVE_WASM_INCLUDE ${CMAKE_BINARY_DIR}/wasm-include)
  file(MAKE_DIRECTORY ${RECURVE_WASM_INCLUDE})
  foreach(lib CGAL boost)
    if(NOT EXISTS ${RECURVE_WASM_INCLUDE}/${lib})
      file(CREATE_LINK /usr/include/${lib} ${RECURVE_WASM_INCLUDE}/${lib} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(recurve_core SYSTEM PUBLIC ${RECURVE_WASM_INCLUDE})
  # No rounding modes and no GMP in WebAssembly; CGAL's filtered predicates throw and
  # catch internally, so exceptions must work.
  target_compile_definitions(recurve_core PUBLIC CGAL_ALWAYS_ROUND_TO_NEAREST CGAL_DISABLE_GMP=1
                                                 CGAL_NO_GMP=1 NDEBUG)
  # The descriptors' About texts stay out of the wasm (see RECURVE_ABOUT in algorithm.hpp):
  # the page has them from its generated list, and the wasm has a size budget.
  target_compile_definitions(recurve_core PRIVATE RECURVE_WITHOUT_ABOUT_TEXT)
  # Link-time optimisation across the translation units: 9 KB less gzipped wasm, and auto
  # at 1e5 points 8% faster in Node (CNCUR's edits the same).
  target_compile_options(recurve_core PUBLIC -O3 -flto -fwasm-exceptions)

  file(GLOB RECURVE_WASM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cpp/wasm/*.cpp)
  # The wasm has a size budget (300 KB gzipped, as .ci/pack.mjs measures it). The code off
  # the reconstruction path (datasets, metrics, benchmarks, file reading, the bindings'
  # conversions) is compiled for size, and the link optimises for size (-Oz: binaryen's
  # passes; the C++ is still -O3). So are SIG-connect2D (there to compare with; 47 against
  # 49 ms at 2e4 points), Crust, NN-Crust, and the linear passes of polyline extraction,
  # validation, the Delaunay-edges call and auto's crossings between samples. The link at -Oz rather than -Os saved 5 KB and
  # costs about 5% (CNCUR and auto at 1e5 in Node) and 27% on OTR. The stray-point rule is
  # -O1: at -Os or -Oz, auto on 1e5 curve samples with 5% strays took 1.2 to 1.9 times as
  # long as on the curve alone, at -O1 0.75 times (0.4 KB more than -Os).
  # So is the Session: with auto's windows its -O3 build made the module 9 KB larger
  # (308 KB); at -Oz CNCUR's edits at 1e5 in wasm take 0.29 ms against 0.12 (median) and
  # a load of 1e5 points 0.7 s against 0.3 (clang's minsize on the windows' functions
  # alone saved nothing under LTO). Not OTR's or alpha's C++: for size, OTR ran 13x and alpha 2.5x slower; nor CNCUR's or
  # the reconstruct() pipeline's (23% and 10% slower for 1.3 KB each). emmalloc instead of
  # dlmalloc saves 3.2 KB at no cost measured (auto and CNCUR at 1e5 and CNCUR's edits, in
  # Node: within noise); CGAL allocates its triangulation in blocks.
  file(GLOB RECURVE_IO_SOURCES CONFIGURE_DEPENDS ${RECURVE_SRC}/io/*.cpp)
  set_source_files_properties(
    ${RECURVE_EVAL_SOURCES} ${RECURVE_WASM_SOURCES} ${RECURVE_IO_SOURCES}
    ${RECURVE_SRC}/algorithms/sig/sig_connect2d.cpp ${RECURVE_SRC}/algorithms/sig/region.cpp
    ${RECURVE_SRC}/algorithms/crust.cpp ${RECURVE_SRC}/algorithms/nn_crust.cpp
    ${RECURVE_SRC}/core/polylines.cpp ${RECURVE_SRC}/core/delaunay_edges.cpp
    ${RECURVE_SRC}/core/validation.cpp ${RECURVE_SRC}/algorithms/crossings.cpp
    ${RECURVE_SRC}/session/session.cpp
    PROPERTIES COMPILE_OPTIONS -Oz)
  set_source_files_properties(${RECURVE_SRC}/algorithms/stray_points.cpp PROPERTIES COMPILE_OPTIONS -O1)
  add_executable(recurve_wasm ${RECURVE_WASM_SOURCES})
  target_link_libraries(recurve_wasm PRIVATE recurve_eval)
  recurve_target(recurve_wasm)
  set_target_properties(recurve_wasm PROPERTIES OUTPUT_NAME recurve SUFFIX .mjs)
  target_link_options(recurve_wasm PRIVATE
    -Oz -flto -fwasm-exceptions --bind
    -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB -sMODULARIZE=1 -sEXPORT_ES6=1
    -sENVIRONMENT=web,worker -sEXPORT_NAME=createRecurveModule
    -sEXPORTED_RUNTIME_METHODS=[] -sFILESYSTEM=0 -sMALLOC=emmalloc)
  return()
endif()

find_package(CGAL REQUIRED)
target_link_libraries(recurve_core PUBLIC CGAL::CGAL)
if(RECURVE_FUZZ)
  foreach(target parse_points reconstruct)
    add_executable(fuzz_${target} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE recurve_core)
    recurve_target(fuzz_${target})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

file(GLOB RECURVE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cpp/cli/*.cpp)
add_executable(recurve ${RECURVE_CLI_SOURCES})
target_link_libraries(recurve PRIVATE recurve_eval)
recurve_target(recurve)

enable_testing()
find_package(GTest REQUIRED)
file(GLOB RECURVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cpp/*.cpp)
add_executable(recurve_tests ${RECURVE_TEST_SOURCES})
target_link_libraries(recurve_tests PRIVATE recurve_eval GTest::gtest GTest::gtest_main)
target_include_directories(recurve_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/cpp)
recurve_target(recurve_tests)
target_compile_definitions(recurve_tests PRIVATE
  RECURVE_REAL_DATA="${CMAKE_SOURCE_DIR}/tests/data/real"
  RECURVE_FORMAT_DATA="${CMAKE_SOURCE_DIR}/tests/data/formats"
  RECURVE_CLI="$<TARGET_FILE:recurve>")
include(GoogleTest)
# A hung test fails after five minutes instead of stalling the run. Each build tree has a
# temporary folder of its own (GoogleTest's TempDir), so the suites of two checkouts run at
# once never write the same files.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)
gtest_discover_tests(recurve_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 ENVIRONMENT "TEST_TMPDIR=${CMAKE_BINARY_DIR}/test-tmp/")
