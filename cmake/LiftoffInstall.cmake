# Install rules and the CMake / pkg-config packages (docs/install.md).
#   cmake --install build --prefix P
# installs the library(ies), headers, the `liftoff` program, its man page, the Python package,
# P/lib/cmake/liftoff (find_package(liftoff) -> liftoff::liftoff) and P/lib/pkgconfig/liftoff.pc.
#
# Library targets are exported from LIFTOFF_EXPORTED_TARGETS: the per-module libraries of
# src/CMakeLists.txt and the umbrella `liftoff` (liftoff::liftoff, the documented one).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LIFTOFF_EXPORTED_TARGETS liftoff ${LIFTOFF_MODULE_TARGETS} CACHE INTERNAL "library targets exported as liftoff::<name>")
set(LIFTOFF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/liftoff)

# Include directories given as plain source paths become build-only: the installed package
# points at <prefix>/include instead (INCLUDES DESTINATION below).
foreach(t ${LIFTOFF_EXPORTED_TARGETS})
  get_target_property(dirs ${t} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    set(wrapped "")
    foreach(d ${dirs})
      if(d MATCHES "^\\$<")
        list(APPEND wrapped "${d}")
      else()
        list(APPEND wrapped "$<BUILD_INTERFACE:${d}>")
      endif()
    endforeach()
    set_target_properties(${t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${wrapped}")
  endif()
endforeach()

install(TARGETS ${LIFTOFF_EXPORTED_TARGETS} EXPORT liftoffTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/liftoff DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(EXPORT liftoffTargets NAMESPACE liftoff:: DESTINATION ${LIFTOFF_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/liftoffConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/liftoffConfig.cmake INSTALL_DESTINATION ${LIFTOFF_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/liftoffConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/liftoffConfig.cmake ${PROJECT_BINARY_DIR}/cmake/liftoffConfigVersion.cmake
  DESTINATION ${LIFTOFF_INSTALL_CMAKEDIR})

# pkg-config: the static library needs its dependencies' flags (Requires.private for those
# that ship a .pc file; the header-only ones need only their include directories).
# Libs lists the module archives top layer first, so that a single-pass linker resolves them.
set(LIFTOFF_PC_LIBS "")
foreach(t ${LIFTOFF_MODULE_TARGETS})
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    set(LIFTOFF_PC_LIBS "-l${t} ${LIFTOFF_PC_LIBS}")
  endif()
endforeach()
string(STRIP "${LIFTOFF_PC_LIBS}" LIFTOFF_PC_LIBS)
# Relocatable: prefix is the .pc file's folder back up to the prefix (${pcfiledir}/../..).
file(RELATIVE_PATH LIFTOFF_PC_UP /P/${CMAKE_INSTALL_LIBDIR}/pkgconfig /P)
string(REGEX REPLACE "/$" "" LIFTOFF_PC_UP "${LIFTOFF_PC_UP}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/liftoff.pc.in ${PROJECT_BINARY_DIR}/cmake/liftoff.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/liftoff.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The program and its manual page (generated from --help, so it cannot drift).
install(TARGETS liftoff_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/doc/liftoff.1
  COMMAND ${CMAKE_COMMAND} -DLIFTOFF=$<TARGET_FILE:liftoff_cli> -DVERSION=${PROJECT_VERSION}
          -DOUT=${PROJECT_BINARY_DIR}/doc/liftoff.1 -P ${PROJECT_SOURCE_DIR}/cmake/LiftoffManPage.cmake
  DEPENDS liftoff_cli ${PROJECT_SOURCE_DIR}/cmake/LiftoffManPage.cmake
  COMMENT "liftoff: man page from --help")
add_custom_target(liftoff_man ALL DEPENDS ${PROJECT_BINARY_DIR}/doc/liftoff.1)
install(FILES ${PROJECT_BINARY_DIR}/doc/liftoff.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/schema/ DESTINATION ${CMAKE_INSTALL_DATADIR}/liftoff/schema OPTIONAL)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/liftoff/cases)

# The Python package (pure-Python files + the extensions) in FindPython's site-arch directory
# (LIFTOFF_INSTALL_PYTHONDIR, set in python/CMakeLists.txt), with a _paths.py pointing at
# share/liftoff; the installed program finds it relative to itself (apps/cmd_plot.cpp).
if(TARGET _liftoff)
  install(TARGETS _liftoff _trade LIBRARY DESTINATION ${LIFTOFF_INSTALL_PYTHONDIR}/liftoff)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/liftoff/ DESTINATION ${LIFTOFF_INSTALL_PYTHONDIR}/liftoff
    FILES_MATCHING PATTERN "*.py" PATTERN "_paths.py" EXCLUDE PATTERN "__pycache__" EXCLUDE)
  install(FILES ${PROJECT_BINARY_DIR}/python-install/_paths.py DESTINATION ${LIFTOFF_INSTALL_PYTHONDIR}/liftoff)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/apps/cmd_plot.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/apps
    PROPERTIES COMPILE_DEFINITIONS "LIFTOFF_INSTALL_PYTHONDIR=\"${LIFTOFF_INSTALL_PYTHONDIR}\"")
endif()

# Data files, found relative to the installed program (<prefix>/bin/liftoff -> <prefix>/share/liftoff):
# the land polygons (keep_out: {land: true}, the maps' coastlines) and plotly.js (liftoff report),
# both made by `make setup` in third_party_data/. Missing ones are skipped (the maps then say so).
install(FILES ${PROJECT_SOURCE_DIR}/third_party_data/land-50m.geojson DESTINATION ${CMAKE_INSTALL_DATADIR}/liftoff OPTIONAL)
set(_liftoff_npm ${PROJECT_SOURCE_DIR}/third_party_data/node_modules)
install(FILES ${_liftoff_npm}/plotly.js-basic-dist-min/plotly-basic.min.js DESTINATION ${CMAKE_INSTALL_DATADIR}/liftoff OPTIONAL)
install(FILES ${_liftoff_npm}/plotly.js-basic-dist-min/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/liftoff
        RENAME plotly.js.LICENSE OPTIONAL)
install(FILES ${_liftoff_npm}/world-atlas/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/liftoff
        RENAME world-atlas.LICENSE OPTIONAL)

# The install route, tested as a user takes it (docs/install.md): tests/install/cmake_install.sh.
if(BUILD_TESTING)
  add_test(NAME install.cmake
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/cmake_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${Python3_EXECUTABLE} ${LIFTOFF_INSTALL_PYTHONDIR} ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(install.cmake PROPERTIES TIMEOUT 300)
endif()

# The version the program prints is the project's (src/liftoff/io/version.hpp follows it).
if(BUILD_TESTING)
  add_test(NAME cli.version COMMAND liftoff_cli --version)
  set_tests_properties(cli.version PROPERTIES
    PASS_REGULAR_EXPRESSION "^liftoff ${PROJECT_VERSION}\nresult schema_version [0-9]+\nIPOPT 3")
endif()
