cmake_minimum_required(VERSION 3.25)
project(Shard VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "MPI-parallel SPH hydrocode for impact, spall and brittle fracture")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHARD_WERROR "Treat warnings as errors" OFF)
option(SHARD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHARD_BUILD_TESTS "Build the unit and regression tests" ON)
option(SHARD_FUZZ "Build the libFuzzer deck-loader target (needs clang)" OFF)

find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "Shard needs a parallel (MPI) build of HDF5: install libhdf5-openmpi-dev")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(METIS REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)

add_library(shard_warnings INTERFACE)
target_compile_options(shard_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SHARD_WERROR}>:-Werror>)
if(SHARD_SANITIZE)
  target_compile_options(shard_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(shard_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The code version travels into every output file.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE SHARD_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SHARD_GIT_DESCRIBE)
  set(SHARD_GIT_DESCRIBE "unknown")
endif()
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/shard/version.hpp @ONLY)

# One library holds the whole solver; the executables are thin.
file(GLOB_RECURSE SHARD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER SHARD_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
list(FILTER SHARD_SOURCES EXCLUDE REGEX ".*/src/app/bench_main\\.cpp$")
add_library(shard_lib STATIC ${SHARD_SOURCES})
target_include_directories(shard_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(shard_lib SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(shard_lib PUBLIC ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
target_link_libraries(shard_lib PUBLIC MPI::MPI_CXX MPI::MPI_C ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES}
                      Eigen3::Eigen GSL::gsl METIS::METIS tomlplusplus::tomlplusplus
                      CLI11::CLI11 shard_warnings)

add_executable(shard src/app/main.cpp)
target_link_libraries(shard PRIVATE shard_lib)
add_executable(shard-bench src/app/bench_main.cpp)
target_link_libraries(shard-bench PRIVATE shard_lib)

if(SHARD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
