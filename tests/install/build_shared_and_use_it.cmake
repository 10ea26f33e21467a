# Builds the library and the CLI once more as a shared library (BUILD_SHARED_LIBS=ON), then installs that
# build and uses it as build_example_against_install.cmake does: the installed CLI must find libhexdual.so
# through its RPATH, and the examples must link and run against it (cmake -P script).
# Arguments (-D): SOURCE_DIR, SCRATCH, CXX; LAUNCHER (a compiler launcher such as ccache) may be empty.
foreach(argument SOURCE_DIR SCRATCH CXX)
  if(NOT DEFINED ${argument})
    message(FATAL_ERROR "build_shared_and_use_it.cmake needs -D${argument}=...")
  endif()
endforeach()

cmake_minimum_required(VERSION 3.25)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the shared build's ${what} failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()

file(REMOVE_RECURSE ${SCRATCH})
set(shared_build ${SCRATCH}/build)
set(configure_command ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${shared_build} -DCMAKE_BUILD_TYPE=Release
    -DBUILD_SHARED_LIBS=ON -DHEXDUAL_BUILD_TESTS=OFF -DHEXDUAL_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_COMPILER=${CXX})
if(LAUNCHER)
  list(APPEND configure_command -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run_step(configure ${configure_command})
run_step(build ${CMAKE_COMMAND} --build ${shared_build} --parallel 2)
file(GLOB shared_library ${shared_build}/libhexdual*.so*)
if(NOT shared_library)
  message(FATAL_ERROR "the shared build made no libhexdual.so in ${shared_build}")
endif()

set(BUILD_DIR ${shared_build})
set(SCRATCH ${SCRATCH}/use)
include(${CMAKE_CURRENT_LIST_DIR}/build_example_against_install.cmake)
