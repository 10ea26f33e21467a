# Installing hexdual: the library, its headers and the CLI, with a CMake package (find_package(hexdual)
# gives the target hexdual::hexdual) and a pkg-config file (hexdual.pc). examples/ builds against either.
include(CMakePackageConfigHelpers)

set(HEXDUAL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hexdual)
get_target_property(HEXDUAL_LIBRARY_TYPE hexdual_lib TYPE)  # STATIC_LIBRARY or SHARED_LIBRARY

# A shared library carries the version in its name; the installed CLI finds it beside its own prefix.
set_target_properties(hexdual_lib PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
file(RELATIVE_PATH HEXDUAL_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(hexdual PROPERTIES INSTALL_RPATH "$ORIGIN/${HEXDUAL_BIN_TO_LIB}")

install(TARGETS hexdual_lib EXPORT hexdualTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS hexdual RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hexdual DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

install(EXPORT hexdualTargets NAMESPACE hexdual:: DESTINATION ${HEXDUAL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hexdualConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hexdualConfig.cmake INSTALL_DESTINATION ${HEXDUAL_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hexdualConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hexdualConfig.cmake ${PROJECT_BINARY_DIR}/hexdualConfigVersion.cmake
  DESTINATION ${HEXDUAL_CMAKE_DIR})

# A static library's users link its dependencies themselves, so pkg-config must name them as Requires;
# a shared library's are private.
if(HEXDUAL_LIBRARY_TYPE STREQUAL "SHARED_LIBRARY")
  set(HEXDUAL_PC_REQUIRES "eigen3")
  set(HEXDUAL_PC_REQUIRES_PRIVATE "fmt netcdf")
else()
  set(HEXDUAL_PC_REQUIRES "eigen3 fmt netcdf")
  set(HEXDUAL_PC_REQUIRES_PRIVATE "")
endif()
# The prefix is found from the .pc file's own place, so `cmake --install --prefix DIR` gives a working file;
# install dirs given as absolute paths are written as they are.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(HEXDUAL_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH HEXDUAL_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
  string(REGEX REPLACE "/$" "" HEXDUAL_PC_TO_PREFIX "${HEXDUAL_PC_TO_PREFIX}")
  set(HEXDUAL_PC_PREFIX "\${pcfiledir}/${HEXDUAL_PC_TO_PREFIX}")
endif()
foreach(dir LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    set(HEXDUAL_PC_${dir} "${CMAKE_INSTALL_${dir}}")
  else()
    set(HEXDUAL_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
  endif()
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/hexdual.pc.in ${PROJECT_BINARY_DIR}/hexdual.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/hexdual.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
