# Install rules of otg (included from the top-level CMakeLists.txt when OTG_INSTALL is ON):
#   <includedir>/otg/...             every runtime header, the generated tree headers included
#   <datadir>/cmake/otg/             CMake package: find_package(otg CONFIG) -> otg::runtime,
#                                    and otg::eigen if otg was configured with Eigen 3.4
#   <datadir>/pkgconfig/otg.pc       pkg-config file (Cflags only: the library is header-only)
# The tools (otg-codegen, otg) install their own rules in codegen/ and cli/.
# The package is architecture independent (headers only), hence <datadir> rather than <libdir>.
include(CMakePackageConfigHelpers)

set(OTG_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/otg" CACHE STRING
    "Where to install the CMake package files of otg (relative to the prefix)")
set(OTG_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig" CACHE STRING
    "Where to install otg.pc (relative to the prefix)")
mark_as_advanced(OTG_INSTALL_CMAKEDIR OTG_INSTALL_PKGCONFIGDIR)

# Headers
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/otg
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")

# Targets. otg::eigen has its own export set so that a consumer without Eigen still gets
# otg::runtime (otgConfig.cmake loads otgEigenTargets.cmake only if it finds Eigen).
install(TARGETS otg_runtime EXPORT otgTargets)
install(EXPORT otgTargets NAMESPACE otg:: DESTINATION ${OTG_INSTALL_CMAKEDIR})
if(TARGET otg_eigen)
  set(OTG_EXPORT_EIGEN ON)
  install(TARGETS otg_eigen EXPORT otgEigenTargets)
  install(EXPORT otgEigenTargets NAMESPACE otg:: DESTINATION ${OTG_INSTALL_CMAKEDIR})
else()
  set(OTG_EXPORT_EIGEN OFF)
endif()

# Package configuration and version files
configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/otgConfig.cmake.in
  ${PROJECT_BINARY_DIR}/otgConfig.cmake
  INSTALL_DESTINATION ${OTG_INSTALL_CMAKEDIR})
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/otgConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion
  ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/otgConfig.cmake ${PROJECT_BINARY_DIR}/otgConfigVersion.cmake
        DESTINATION ${OTG_INSTALL_CMAKEDIR})

# pkg-config. otg.pc names absolute paths, so it is written at install time: then it is right
# for the prefix actually installed to (`cmake --install --prefix`, CPack), not only for
# CMAKE_INSTALL_PREFIX at configure time.
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(_otg_pc_includedir "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(_otg_pc_includedir "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
set(_otg_pc "${PROJECT_BINARY_DIR}/pkgconfig/otg.pc")
install(CODE "
  set(OTG_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(OTG_PC_INCLUDEDIR [==[${_otg_pc_includedir}]==])
  set(PROJECT_DESCRIPTION [==[${PROJECT_DESCRIPTION}]==])
  set(PROJECT_VERSION [==[${PROJECT_VERSION}]==])
  configure_file([==[${CMAKE_CURRENT_LIST_DIR}/otg.pc.in]==] [==[${_otg_pc}]==] @ONLY)
")
install(FILES ${_otg_pc} DESTINATION ${OTG_INSTALL_PKGCONFIGDIR})
unset(_otg_pc)
unset(_otg_pc_includedir)
