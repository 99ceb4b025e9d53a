# libFuzzer targets (docs/hardening.md): a separate small CMake project built with clang, while
# the main build uses g++. It adds the main tree as a subdirectory (EXCLUDE_FROM_ALL) so that only
# what the fuzzers link is built, all of it instrumented (coverage + ASan + UBSan).
#   CC=clang CXX=clang++ cmake -S tests/fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
# scripts/fuzz.sh does that and runs each target.
cmake_minimum_required(VERSION 3.25)
project(sailforce_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with CC=clang CXX=clang++ (scripts/fuzz.sh does)")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(SAILFORCE_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(SAILFORCE_SANITIZE OFF CACHE BOOL "" FORCE)  # the options below instead
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../.." sailforce EXCLUDE_FROM_ALL)

foreach(target fuzz_scenario fuzz_map)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endforeach()
target_link_libraries(fuzz_scenario PRIVATE sailforce::sailforce)
# The attitude laws come from the shipped plugin, built instrumented like the rest. clang links the
# sanitizer runtime into the executable only: the plugin's __asan_* references resolve there when
# it is loaded, so this build lifts the plugin's --no-undefined.
target_link_options(attitude_laws PRIVATE "LINKER:-z,undefs")
add_dependencies(fuzz_scenario attitude_laws)
target_compile_definitions(fuzz_scenario PRIVATE SAILFORCE_ATTITUDE_LAWS_PLUGIN="$<TARGET_FILE:attitude_laws>")
target_link_libraries(fuzz_map PRIVATE sailforce::earth)
