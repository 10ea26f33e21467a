cmake_minimum_required(VERSION 3.25)
project(hexdual VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXDUAL_BUILD_TESTS "Build the test suite" ON)
option(HEXDUAL_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
option(HEXDUAL_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
option(HEXDUAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python module needs pybind11 and Python's headers; a fuzzing build (clang, no tests) leaves it out. In a
# sanitized build its tests run in an interpreter that preloads the sanitizer runtimes (tests/CMakeLists.txt).
if(HEXDUAL_BUILD_FUZZERS)
  set(HEXDUAL_PYTHON_DEFAULT OFF)
else()
  set(HEXDUAL_PYTHON_DEFAULT ON)
endif()
option(HEXDUAL_BUILD_PYTHON "Build the Python module in bindings/python (needs pybind11-dev, python3-dev)"
       ${HEXDUAL_PYTHON_DEFAULT})

if(HEXDUAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tsl-ordered-map REQUIRED)
# LBFGS++ (Debian's liblbfgspp-dev) is header-only and ships no CMake package.
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h PATH_SUFFIXES include REQUIRED)
# netCDF (Debian's libnetcdf-dev) reads and writes Exodus II files; it ships a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)

# The library: one folder per layer; each layer includes only the layers listed before it.
set(HEXDUAL_LAYERS topology mesh geometry io validate generate dual ops flip search)
set(HEXDUAL_SOURCES)
foreach(layer IN LISTS HEXDUAL_LAYERS)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  list(APPEND HEXDUAL_SOURCES ${layer_sources})
endforeach()

# The flip recipes in data/flips/ are data the library reads: compiled in as a table of strings.
file(GLOB HEXDUAL_RECIPE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/flips/*.recipe)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HEXDUAL_RECIPE_FILES})
set(recipe_table "")
foreach(recipe_file IN LISTS HEXDUAL_RECIPE_FILES)
  get_filename_component(recipe_side ${recipe_file} NAME_WE)
  file(READ ${recipe_file} recipe_text)
  string(APPEND recipe_table "{\"${recipe_side}\", R\"hexdual_recipe(${recipe_text})hexdual_recipe\"},\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/flip_recipe_data.inc CONTENT "${recipe_table}" @ONLY)

include(GNUInstallDirs)
add_library(hexdual_lib ${HEXDUAL_SOURCES})
add_library(hexdual::hexdual ALIAS hexdual_lib)
target_include_directories(hexdual_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_target_properties(hexdual_lib PROPERTIES OUTPUT_NAME hexdual EXPORT_NAME hexdual)
target_include_directories(hexdual_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Only Eigen appears in the public headers. fmt and netCDF are linked into the library, so a static library
# passes them on to its users' link line; the header-only tsl, nlohmann-json and LBFGS++ are needed only to
# build it.
target_link_libraries(hexdual_lib PUBLIC Eigen3::Eigen
  PRIVATE fmt::fmt PkgConfig::NETCDF $<BUILD_INTERFACE:tsl::ordered_map> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_include_directories(hexdual_lib SYSTEM PRIVATE $<BUILD_INTERFACE:${LBFGSPP_INCLUDE_DIR}>)
target_compile_features(hexdual_lib PUBLIC cxx_std_20)
target_compile_options(hexdual_lib PRIVATE -Wall -Wextra -Wpedantic)

add_subdirectory(cli)
if(HEXDUAL_BUILD_PYTHON)
  # The module is a shared object, so the static library it links must be position-independent too.
  set_target_properties(hexdual_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Debian's python3, whose packages (numpy, pytest, meshio) the tests use, unless another is named.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(bindings/python)
endif()
include(cmake/install.cmake)

enable_testing()
if(HEXDUAL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HEXDUAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HEXDUAL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
