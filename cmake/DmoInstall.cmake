# Install rules of the library: the static archive of each layer, the public
# headers, an exported CMake package (find_package(dmo) gives dmo::dmo, and
# each layer as dmo::<layer>) and a pkg-config file. The CLI, its man page and
# its completion are installed by apps/.
#
# DMO_INSTALL_TARGETS is the one list of exported library targets.
include(CMakePackageConfigHelpers)

set(DMO_INSTALL_TARGETS dmo)
set(DMO_PC_LAYER_LIBS "")
# The layers top down: the link order a static library needs.
foreach(layer optimizer surface io geometry metrics mesh)
  list(APPEND DMO_INSTALL_TARGETS dmo_${layer})
  string(APPEND DMO_PC_LAYER_LIBS " -ldmo_${layer}")
endforeach()
set(DMO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/dmo)

install(TARGETS ${DMO_INSTALL_TARGETS} EXPORT dmoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/dmo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT dmoTargets NAMESPACE dmo:: DESTINATION ${DMO_INSTALL_CMAKEDIR})

# A static library's private link dependencies are linked into every program
# that uses it, so the package finds them too. (Eigen is header-only and
# compiled into the library: consumers need nothing of it.)
set(DMO_CONFIG_DEPENDENCIES "find_dependency(OpenMP COMPONENTS CXX)\n")
set(DMO_PC_LIBS "")
if(ZLIB_FOUND)
  string(APPEND DMO_CONFIG_DEPENDENCIES "find_dependency(ZLIB)\n")
  string(APPEND DMO_PC_LIBS " -lz")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dmoConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/dmoConfig.cmake
                              INSTALL_DESTINATION ${DMO_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dmoConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dmoConfig.cmake ${PROJECT_BINARY_DIR}/dmoConfigVersion.cmake
        DESTINATION ${DMO_INSTALL_CMAKEDIR})

# pkg-config: the prefix is found from the file's own place, so the file stays
# right under `cmake --install --prefix DIR` (the configured prefix may differ).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(DMO_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH DMO_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" DMO_PC_UP "${DMO_PC_UP}")
  set(DMO_PC_PREFIX "\${pcfiledir}/${DMO_PC_UP}")
endif()
cmake_path(APPEND DMO_PC_LIBDIR "\${prefix}" "${CMAKE_INSTALL_LIBDIR}")
cmake_path(APPEND DMO_PC_INCLUDEDIR "\${prefix}" "${CMAKE_INSTALL_INCLUDEDIR}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/dmo.pc.in ${PROJECT_BINARY_DIR}/dmo.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/dmo.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
