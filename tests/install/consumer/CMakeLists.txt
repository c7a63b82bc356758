# A minimal project that uses otg the way an application would (tests/install drives it):
#   default:               find_package(otg CONFIG REQUIRED) from an installed prefix
#   -DOTG_SUBDIR=<path>:   add_subdirectory of an otg source tree
#   -DOTG_CONSUMER_EIGEN=ON: also build consumer_eigen against otg::eigen (required then)
cmake_minimum_required(VERSION 3.25)
project(otg_consumer LANGUAGES CXX)

set(OTG_SUBDIR "" CACHE PATH "otg source tree to add with add_subdirectory (empty: find_package)")
option(OTG_CONSUMER_EIGEN "Build consumer_eigen, linked to otg::eigen" OFF)

if(OTG_SUBDIR)
  add_subdirectory(${OTG_SUBDIR} otg)
  if(OTG_CONSUMER_EIGEN AND NOT TARGET otg::eigen)
    message(FATAL_ERROR "otg::eigen is not defined")
  endif()
else()
  if(OTG_CONSUMER_EIGEN)
    find_package(otg 0.1 CONFIG REQUIRED COMPONENTS eigen)
  else()
    find_package(otg 0.1 CONFIG REQUIRED)
  endif()
  message(STATUS "otg ${otg_VERSION} from ${otg_DIR}")
endif()

# otg::runtime carries -ffp-contract=off to its users (runtime/CMakeLists.txt): without it a
# consumer built with -march=native would not run the arithmetic that was verified.
get_target_property(_otg_options otg::runtime INTERFACE_COMPILE_OPTIONS)
if(NOT _otg_options MATCHES "-ffp-contract=off")
  message(FATAL_ERROR "otg::runtime does not carry -ffp-contract=off (INTERFACE_COMPILE_OPTIONS: ${_otg_options})")
endif()

# No C++ standard is set here: otg::runtime requires C++20 itself.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE otg::runtime)

if(OTG_CONSUMER_EIGEN)
  add_executable(consumer_eigen main_eigen.cpp)
  target_link_libraries(consumer_eigen PRIVATE otg::eigen)
endif()
