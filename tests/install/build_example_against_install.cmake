# Installs the build tree into a scratch prefix and uses it as another project would (cmake -P script):
#   1. the installed CLI runs;
#   2. examples/ configures with find_package(hexdual), builds and its program passes its checks;
#   3. the same program builds with nothing but `pkg-config --cflags --libs hexdual`;
#   4. every installed header compiles on its own against the installed tree (no header needs src/);
#   5. the installed Python module, when it was built, imports from the prefix and composes the pillow.
# Arguments (-D): BUILD_DIR, SOURCE_DIR, SCRATCH, CXX.
foreach(argument BUILD_DIR SOURCE_DIR SCRATCH CXX)
  if(NOT DEFINED ${argument})
    message(FATAL_ERROR "build_example_against_install.cmake needs -D${argument}=...")
  endif()
endforeach()

function(run_checked what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${SCRATCH})
set(prefix ${SCRATCH}/prefix)
run_checked("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

run_checked("installed hexdual --version" ${prefix}/bin/hexdual --version)
if(NOT last_output MATCHES "^hexdual [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "installed hexdual --version printed '${last_output}'")
endif()

function(check_example_output program)
  run_checked("${program}" ${program} ${SCRATCH}/pillow.mesh)
  foreach(expected "after the pillow 4, after the face shrink 4" "hexes: 7; the \\(0,3\\) side of the 4-cube: yes"
                   "valid: yes")
    if(NOT last_output MATCHES "${expected}")
      message(FATAL_ERROR "${program} did not print '${expected}':\n${last_output}")
    endif()
  endforeach()
  if(NOT EXISTS ${SCRATCH}/pillow.mesh)
    message(FATAL_ERROR "${program} wrote no ${SCRATCH}/pillow.mesh")
  endif()
  file(REMOVE ${SCRATCH}/pillow.mesh)
endfunction()

# 2. find_package
run_checked("configuring examples/" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${SCRATCH}/build
            -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run_checked("building examples/" ${CMAKE_COMMAND} --build ${SCRATCH}/build)
check_example_output(${SCRATCH}/build/pillow_then_shrink)

# 3. pkg-config
file(GLOB_RECURSE pc_files ${prefix}/*/hexdual.pc)
list(LENGTH pc_files pc_count)
if(NOT pc_count EQUAL 1)
  message(FATAL_ERROR "expected one installed hexdual.pc, found: ${pc_files}")
endif()
get_filename_component(pc_dir ${pc_files} DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${pc_dir})
run_checked("pkg-config" pkg-config --cflags --libs hexdual)
string(STRIP "${last_output}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
run_checked("compiling with pkg-config's flags" ${CXX} -std=c++20 -O1 -o ${SCRATCH}/pillow_then_shrink_pc
            ${SOURCE_DIR}/examples/pillow_then_shrink.cpp ${pc_flags})
# pkg-config gives no RPATH: a program linked to a shared libhexdual finds it as any such program does.
file(GLOB installed_shared ${prefix}/*/libhexdual.so)
if(installed_shared)
  get_filename_component(installed_lib_dir ${installed_shared} DIRECTORY)
  set(ENV{LD_LIBRARY_PATH} ${installed_lib_dir})
endif()
check_example_output(${SCRATCH}/pillow_then_shrink_pc)

# 4. every header on its own, against the installed tree only
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/hexdual/*.h)
list(LENGTH headers header_count)
if(header_count LESS 40)
  message(FATAL_ERROR "only ${header_count} headers were installed")
endif()
run_checked("pkg-config --cflags" pkg-config --cflags hexdual)
string(STRIP "${last_output}" cflags)
separate_arguments(cflags UNIX_COMMAND "${cflags}")
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${header} stem)
  file(WRITE ${SCRATCH}/headers/${stem}.cpp "#include \"${header}\"\n")
  run_checked("compiling ${header} on its own" ${CXX} -std=c++20 -fsyntax-only ${cflags} ${SCRATCH}/headers/${stem}.cpp)
endforeach()

# 5. the Python module, found under the prefix alone (a shared libhexdual through the module's RPATH)
file(GLOB_RECURSE python_packages ${prefix}/*/__init__.py)
list(FILTER python_packages INCLUDE REGEX "/hexdual/__init__\\.py$")
if(python_packages)
  list(GET python_packages 0 python_init)
  get_filename_component(python_package ${python_init} DIRECTORY)
  get_filename_component(python_dir ${python_package} DIRECTORY)
  unset(ENV{LD_LIBRARY_PATH})
  set(ENV{PYTHONPATH} ${python_dir})
  run_checked("the installed Python module" /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_python_module.py)
  if(NOT last_output MATCHES "^${python_package}/__init__.py [0-9]+\\.[0-9]+\\.[0-9]+")
    message(FATAL_ERROR "the installed module is not the one imported: ${last_output}")
  endif()
  set(python_checked ", imported the Python module")
endif()
message(STATUS "installed, built examples/ with find_package and pkg-config, compiled ${header_count} headers${python_checked}")
