# libFuzzer targets, one per reader. Configure the whole project with clang++ and HEXDUAL_BUILD_FUZZERS=ON:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DHEXDUAL_BUILD_FUZZERS=ON
# The library is instrumented for coverage (fuzzer-no-link); each target links libFuzzer, ASan and UBSan.
# Each registers a CTest test that fuzzes for 20 s from a copy of its seed corpus in the build folder.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HEXDUAL_BUILD_FUZZERS needs clang++ (libFuzzer); set CMAKE_CXX_COMPILER=clang++")
endif()

set(HEXDUAL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
target_compile_options(hexdual_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
target_link_options(hexdual_lib INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)  # not installed

set(HEXDUAL_FUZZ_READERS medit vtk gmsh abaqus exodus)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_read_ovm.cpp AND EXISTS ${PROJECT_SOURCE_DIR}/src/io/ovm.cpp)
  list(APPEND HEXDUAL_FUZZ_READERS ovm)
endif()

foreach(reader IN LISTS HEXDUAL_FUZZ_READERS)
  set(target fuzz_read_${reader})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hexdual_lib)
  target_compile_options(${target} PRIVATE ${HEXDUAL_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${HEXDUAL_FUZZ_FLAGS})
  set(corpus_copy ${CMAKE_CURRENT_BINARY_DIR}/corpus/${reader})
  add_test(NAME ${target}_setup
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader} ${corpus_copy})
  add_test(NAME ${target}
    COMMAND ${target} -max_total_time=20 -rss_limit_mb=2048 -timeout=10 ${corpus_copy})
  set_tests_properties(${target}_setup PROPERTIES FIXTURES_SETUP ${target}_corpus)
  set_tests_properties(${target} PROPERTIES FIXTURES_REQUIRED ${target}_corpus TIMEOUT 120 LABELS fuzz)
endforeach()
