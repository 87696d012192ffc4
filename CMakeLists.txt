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

# The core: every algorithm, shared by the CLI, the tests and the wasm module.
file(GLOB RECURVE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cpp/src/*.cpp)
add_library(recurve_core STATIC ${RECURVE_CORE_SOURCES})
target_include_directories(recurve_core PUBLIC ${CMAKE_SOURCE_DIR}/cpp/include
                                        PRIVATE ${CMAKE_SOURCE_DIR}/cpp/src)
if(NOT EMSCRIPTEN)
  target_compile_options(recurve_core PRIVATE -Wall -Wextra -Wpedantic)
endif()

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
  target_compile_options(recurve_core PUBLIC -O3 -fwasm-exceptions)

  add_executable(recurve_wasm ${CMAKE_SOURCE_DIR}/cpp/wasm/bindings.cpp)
  target_link_libraries(recurve_wasm PRIVATE recurve_core)
  set_target_properties(recurve_wasm PROPERTIES OUTPUT_NAME recurve SUFFIX .mjs)
  target_link_options(recurve_wasm PRIVATE
    -O3 -fwasm-exceptions --bind
    -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB -sMODULARIZE=1 -sEXPORT_ES6=1
    -sENVIRONMENT=web,worker -sEXPORT_NAME=createRecurveModule
    -sEXPORTED_RUNTIME_METHODS=[] -sFILESYSTEM=0)
  return()
endif()

find_package(CGAL REQUIRED)
target_link_libraries(recurve_core PUBLIC CGAL::CGAL)
if(RECURVE_FUZZ)
  foreach(target parse_points reconstruct)
    add_executable(fuzz_${target} ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE recurve_core)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

add_executable(recurve ${CMAKE_SOURCE_DIR}/cpp/cli/main.cpp)
target_link_libraries(recurve PRIVATE recurve_core)
target_compile_options(recurve PRIVATE -Wall -Wextra -Wpedantic)





enable_testing()
find_package(GTest REQUIRED)
file(GLOB RECURVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cpp/*.cpp)
add_executable(recurve_tests ${RECURVE_TEST_SOURCES})
target_link_libraries(recurve_tests PRIVATE recurve_core GTest::gtest GTest::gtest_main)
target_include_directories(recurve_tests PRIVATE ${CMAKE_SOURCE_DIR}/cpp/src ${CMAKE_SOURCE_DIR}/tests/cpp)
target_compile_options(recurve_tests PRIVATE -Wall -Wextra)
target_compile_definitions(recurve_tests PRIVATE
  RECURVE_REAL_DATA="${CMAKE_SOURCE_DIR}/tests/data/real"
  RECURVE_CLI="$<TARGET_FILE:recurve>")
include(GoogleTest)
gtest_discover_tests(recurve_tests DISCOVERY_TIMEOUT 60)
