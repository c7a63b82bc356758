cmake_minimum_required(VERSION 3.25)
project(otg VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Online trajectory generation with decision trees as data")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(OTG_TOP_LEVEL ON)
else()
  set(OTG_TOP_LEVEL OFF)
endif()

option(OTG_BUILD_TOOLS "Build otg-codegen, the otg CLI and the verifier" ${OTG_TOP_LEVEL})
option(OTG_BUILD_TESTS "Build the tests" ${OTG_TOP_LEVEL})
option(OTG_BUILD_EXAMPLES "Build the examples" ${OTG_TOP_LEVEL})
option(OTG_BUILD_BENCHMARKS "Build the benchmarks (bench/, needs OTG_BUILD_TOOLS)" ${OTG_TOP_LEVEL})
option(OTG_INSTALL "Generate the install rules (headers, tools, CMake package, otg.pc)" ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)  # before runtime/: its INSTALL_INTERFACE uses CMAKE_INSTALL_INCLUDEDIR

add_subdirectory(runtime)
if(OTG_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/otgInstall.cmake)
endif()

if(OTG_BUILD_TOOLS)
  find_package(nlohmann_json 3 REQUIRED)
  add_subdirectory(codegen)
  add_subdirectory(verify)
  add_subdirectory(reports)
  add_subdirectory(cli)
endif()

if(OTG_BUILD_BENCHMARKS AND OTG_BUILD_TOOLS)
  add_subdirectory(bench)
endif()

if(OTG_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(OTG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
