# Embedding tests: the consumer project in consumer/ built against
#   otg_install                 `cmake --install` of this build into <build>/tests/install/prefix
#   otg_install_find_package    that prefix, with find_package(otg CONFIG REQUIRED)
#   otg_install_pkg_config      that prefix, with `pkg-config --cflags otg` and the compiler alone
#   otg_add_subdirectory        this source tree, with add_subdirectory
# Each runs consumer.cmake (cmake -P); the consumers configure, build and run in a fresh folder.
set(_otg_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
if(TARGET otg_eigen)
  set(_otg_eigen ON)
else()
  set(_otg_eigen OFF)
endif()
set(_otg_common
  -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DGENERATOR=${CMAKE_GENERATOR}
  -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCONFIG=$<CONFIG>
  -DEIGEN=${_otg_eigen})

add_test(NAME otg_add_subdirectory
  COMMAND ${CMAKE_COMMAND} ${_otg_common} -DMODE=add_subdirectory
          -DOTG_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
set_tests_properties(otg_add_subdirectory PROPERTIES TIMEOUT 120)

if(NOT OTG_INSTALL)
  message(STATUS "tests/install: install tests skipped (OTG_INSTALL=OFF)")
  return()
endif()

find_program(OTG_PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
if(NOT OTG_PKG_CONFIG_EXECUTABLE)
  message(STATUS "tests/install: pkg-config not found, otg_install_pkg_config will be skipped")
endif()

set(_otg_tools OFF)
if(TARGET otg-codegen AND TARGET otg)
  set(_otg_tools ON)
endif()
add_test(NAME otg_install
  COMMAND ${CMAKE_COMMAND} ${_otg_common} -DMODE=install
          -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${_otg_prefix} -DTOOLS=${_otg_tools}
          -DOTG_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DBINDIR=${CMAKE_INSTALL_BINDIR}
          -DCMAKEDIR=${OTG_INSTALL_CMAKEDIR} -DPKGCONFIGDIR=${OTG_INSTALL_PKGCONFIGDIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
set_tests_properties(otg_install PROPERTIES TIMEOUT 60 FIXTURES_SETUP otg_installed)

add_test(NAME otg_install_find_package
  COMMAND ${CMAKE_COMMAND} ${_otg_common} -DMODE=find_package
          -DPREFIX=${_otg_prefix} -DCMAKEDIR=${OTG_INSTALL_CMAKEDIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
set_tests_properties(otg_install_find_package PROPERTIES
  TIMEOUT 120 FIXTURES_REQUIRED otg_installed)

add_test(NAME otg_install_pkg_config
  COMMAND ${CMAKE_COMMAND} ${_otg_common} -DMODE=pkg_config
          -DPREFIX=${_otg_prefix} -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
          -DPKGCONFIGDIR=${OTG_INSTALL_PKGCONFIGDIR} -DVERSION=${PROJECT_VERSION}
          -DPKG_CONFIG=${OTG_PKG_CONFIG_EXECUTABLE}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pkg_config
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
set_tests_properties(otg_install_pkg_config PROPERTIES
  TIMEOUT 120 FIXTURES_REQUIRED otg_installed SKIP_REGULAR_EXPRESSION "otg-test-skipped:")
