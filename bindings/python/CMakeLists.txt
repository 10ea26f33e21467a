# The Python module: a package hexdual/ whose __init__.py imports the compiled _hexdual beside it. In the
# build tree it is put together in python/hexdual/, so that PYTHONPATH=BUILD/python imports it; installed,
# it goes to HEXDUAL_PYTHON_INSTALL_DIR (Debian's python3 finds /usr/local/lib/python3/dist-packages only
# through a .pth file, so the default is the versioned path /usr/local/lib/python3.X/dist-packages).
# Python itself is found by the top-level CMakeLists.txt (the tests run its interpreter).
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(HEXDUAL_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where to install the hexdual Python package, relative to the prefix")

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(hexdual_python MODULE ${python_sources})
set(package_dir ${PROJECT_BINARY_DIR}/python/hexdual)
set_target_properties(hexdual_python PROPERTIES OUTPUT_NAME _hexdual LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(hexdual_python PRIVATE hexdual::hexdual)
target_compile_options(hexdual_python PRIVATE -Wall -Wextra -Wpedantic)
# pybind11 links with -flto, which GCC runs serially with a warning; -flto=auto (last one wins) uses the
# make jobserver or the cores instead.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(hexdual_python PRIVATE -flto=auto)
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/hexdual/__init__.py.in ${package_dir}/__init__.py @ONLY)

# A shared libhexdual is found from the installed module through its RPATH.
file(RELATIVE_PATH module_to_lib ${CMAKE_INSTALL_PREFIX}/${HEXDUAL_PYTHON_INSTALL_DIR}/hexdual
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(hexdual_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_lib}")
install(TARGETS hexdual_python LIBRARY DESTINATION ${HEXDUAL_PYTHON_INSTALL_DIR}/hexdual)
install(FILES ${package_dir}/__init__.py DESTINATION ${HEXDUAL_PYTHON_INSTALL_DIR}/hexdual)
