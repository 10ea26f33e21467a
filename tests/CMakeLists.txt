find_package(GTest REQUIRED)
include(GoogleTest)

# C++ tests mirror the source tree: tests/<layer>/<name>_test.cpp.
file(GLOB_RECURSE HEXDUAL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER HEXDUAL_TEST_SOURCES EXCLUDE REGEX "/alloc_failure/")
add_executable(hexdual_tests ${HEXDUAL_TEST_SOURCES} test_support.cpp)
# src/ too: some tests check internal pieces (e.g. io/text_cursor.h).
target_include_directories(hexdual_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hexdual_tests PRIVATE hexdual_lib GTest::gtest_main PkgConfig::NETCDF)  # netCDF: hand-built Exodus files
target_compile_definitions(hexdual_tests PRIVATE
  HEXDUAL_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  HEXDUAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Tests in a suite whose name ends in "Slow" take minutes: CTest label `slow` (CI runs them only in Release).
gtest_discover_tests(hexdual_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Slow.*")
gtest_discover_tests(hexdual_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*Slow.*" PROPERTIES LABELS slow TIMEOUT 1200)

# All-or-nothing under allocation failure: its own executable, since it replaces the global operator new.
file(GLOB HEXDUAL_ALLOC_FAILURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/alloc_failure/*.cpp)
add_executable(hexdual_alloc_failure_tests ${HEXDUAL_ALLOC_FAILURE_SOURCES} test_support.cpp)
target_include_directories(hexdual_alloc_failure_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexdual_alloc_failure_tests PRIVATE hexdual_lib GTest::gtest_main)
target_compile_definitions(hexdual_alloc_failure_tests PRIVATE
  HEXDUAL_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  HEXDUAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(hexdual_alloc_failure_tests DISCOVERY_TIMEOUT 60)

# CLI tests: pytest with Debian's python3, against the built binary; meshio is the independent oracle.
add_test(NAME cli_pytest
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set_tests_properties(cli_pytest PROPERTIES
  ENVIRONMENT "HEXDUAL_BIN=$<TARGET_FILE:hexdual>;HEXDUAL_SHARED_DATA=${CMAKE_SOURCE_DIR}/../shared/data;HEXDUAL_SANITIZED=$<BOOL:${HEXDUAL_SANITIZE}>"
  TIMEOUT 900)

# The Python module's tests: pytest with the same python3 the module was built for, importing it from the
# build tree. A sanitized module needs the sanitizer runtimes loaded first; the interpreter's own memory at
# exit is not a leak of ours, so leak checking is off there.
if(HEXDUAL_BUILD_PYTHON)
  add_test(NAME python_pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set(python_test_environment
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HEXDUAL_SHARED_DATA=${CMAKE_SOURCE_DIR}/../shared/data")
  if(HEXDUAL_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE ubsan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_test_environment "LD_PRELOAD=${asan_runtime} ${ubsan_runtime}" "ASAN_OPTIONS=detect_leaks=0"
         "UBSAN_OPTIONS=print_stacktrace=1")
  endif()
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${python_test_environment}" TIMEOUT 900)
endif()

# 100 smoothed operations on each real mesh take too long under the sanitizers: label slow, one CTest entry
# each (about 26 s and 18 s in Release on an idle core).
foreach(target_test IN ITEMS HundredFaceShrinksOnEachRealMeshEndValid HundredFlipsOrFaceShrinksOnEachRealMeshEndValid)
  add_test(NAME smooth_real_meshes.${target_test} COMMAND hexdual_tests --gtest_filter=SmoothTargetsSlow.${target_test})
  set_tests_properties(smooth_real_meshes.${target_test} PROPERTIES LABELS slow ENVIRONMENT HEXDUAL_SLOW_TESTS=1
                       TIMEOUT 1200)
endforeach()

# The installed package as another project uses it (find_package, pkg-config, every header on its own).
# Not under the sanitizers (nor in a fuzzing build): the consumer would need their runtime on its link line.
if(NOT HEXDUAL_SANITIZE AND NOT HEXDUAL_BUILD_FUZZERS)
  add_test(NAME install_and_build_example
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install_and_build_example -DCXX=${CMAKE_CXX_COMPILER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install/build_example_against_install.cmake)
  set_tests_properties(install_and_build_example PROPERTIES TIMEOUT 900)
  # The same with the library built shared, which the main build does not cover.
  if(NOT BUILD_SHARED_LIBS)
    add_test(NAME shared_library_install_and_build_example
      COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER}
              -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/shared_library_install_and_build_example
              -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/install/build_shared_and_use_it.cmake)
    set_tests_properties(shared_library_install_and_build_example PROPERTIES TIMEOUT 2400)
  endif()
endif()
