cmake_minimum_required(VERSION 3.25)
project(vibrobox VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# The sanitizer build of the suite (scripts/test.sh makes one with clang): AddressSanitizer and
# UndefinedBehaviorSanitizer, any report fatal.
option(VIBROBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(VIBROBOX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Threads REQUIRED)

enable_testing()

# The version, said once (project() above): vibrobox/version.h, generated.
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/vibrobox/version.h @ONLY)
add_library(vibrobox_version INTERFACE)
target_include_directories(vibrobox_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

# The layers, each a library, each including only those listed before it (README, "The code").
include(cmake/EmbedText.cmake)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(tests)
