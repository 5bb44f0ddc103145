cmake_minimum_required(VERSION 3.25)
project(fuzzy-soccer VERSION 1.0.0 LANGUAGES CXX)

# One build for the whole product: each part is a library plus, where it has one, an executable.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FS_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(FS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FS_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)
set(FS_MPI AUTO CACHE STRING "Open MPI for distributed evaluation: AUTO (when found), ON (required) or OFF")
option(FS_FUZZ "Build the libFuzzer targets (clang only; tools/fuzz builds and runs them)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict errors inside std::string's operator+ at -O2/-O3 (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(FS_WERROR)
  add_compile_options(-Werror)
endif()
if(FS_SANITIZE)
  # Sanitizer instrumentation makes GCC's flow analysis report false -Wmaybe-uninitialized
  # errors inside the standard library (std::function in std::regex); the plain build keeps it.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FS_FUZZ)
  # Every library instrumented for coverage and checked by the sanitizers; the fuzz_* targets
  # link libFuzzer's main (fs_fuzz_target).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()
function(fs_fuzz_target name source)
  if(FS_FUZZ)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(FS_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(FS_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
endif()

# Turns a data file into a C++ source that defines `embedded::NAME`, a std::string_view,, so shipped
# defaults (membership functions, configs) are compiled in and binaries run from anywhere.
function(fs_embed_text target name file)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_${name}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT=${out} -DNAME=${name}
            -P ${PROJECT_SOURCE_DIR}/tools/cmake/embed.cmake
    DEPENDS ${file} ${PROJECT_SOURCE_DIR}/tools/cmake/embed.cmake
    COMMENT "Embedding ${file}")
  target_sources(${target} PRIVATE ${out})
endfunction()

include(GNUInstallDirs)
set(FS_DATA_DIR ${CMAKE_INSTALL_DATADIR}/fuzzy-soccer)  # installed data, beside bin/ as share/fuzzy-soccer
add_subdirectory(tools/cli)
add_subdirectory(agent)
add_subdirectory(simplesoccer)
add_subdirectory(trainer)
include(tools/cmake/release.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
