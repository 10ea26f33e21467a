# libFuzzer targets, one per reader and one for operation scripts. Configure the whole project with clang++
# and HEXDUAL_BUILD_FUZZERS=ON:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DHEXDUAL_BUILD_FUZZERS=ON
# The library is instrumented for coverage (fuzzer-no-link); each target links libFuzzer, ASan and UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HEXDUAL_BUILD_FUZZERS needs clang++ (libFuzzer); set CMAKE_CXX_COMPILER=clang++")
endif()

set(HEXDUAL_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
target_compile_options(hexdual_lib PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
target_link_options(hexdual_lib INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)  # not installed

# Each target fuzzes for 20 s from a copy of its seed corpus (corpus/NAME) in the build folder, with the
# dictionary of tokens given after the corpus, if any.
function(hexdual_fuzz_target target corpus)
  set(options "")
  if(ARGC GREATER 2)
    set(options -dict=${CMAKE_CURRENT_SOURCE_DIR}/${ARGV2})
  endif()
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE hexdual_lib)
  target_compile_options(${target} PRIVATE ${HEXDUAL_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE ${HEXDUAL_FUZZ_FLAGS})
  set(corpus_copy ${CMAKE_CURRENT_BINARY_DIR}/corpus/${corpus})
  add_test(NAME ${target}_setup
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus} ${corpus_copy})
  add_test(NAME ${target}
    COMMAND ${target} -max_total_time=20 -rss_limit_mb=2048 -timeout=10 ${options} ${corpus_copy})
  set_tests_properties(${target}_setup PROPERTIES FIXTURES_SETUP ${target}_corpus)
  set_tests_properties(${target} PROPERTIES FIXTURES_REQUIRED ${target}_corpus TIMEOUT 120 LABELS fuzz)
endfunction()

foreach(reader IN ITEMS medit vtk gmsh abaqus exodus ovm)
  hexdual_fuzz_target(fuzz_read_${reader} ${reader})
endforeach()
# Operation scripts on small meshes: all-or-nothing, consistent incidences, exact undo and redo.
hexdual_fuzz_target(fuzz_apply_script script script.dict)
target_include_directories(fuzz_apply_script PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # mesh_fingerprint.h
