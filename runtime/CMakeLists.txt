# otg::runtime — the embeddable, header-only library (standard library only).
add_library(otg_runtime INTERFACE)
add_library(otg::runtime ALIAS otg_runtime)
target_compile_features(otg_runtime INTERFACE cxx_std_20)
target_include_directories(otg_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(otg_runtime PROPERTIES EXPORT_NAME runtime)

# otg::eigen — otg::runtime plus Eigen 3.4, for <otg/eigen.hpp>. Defined only if Eigen is found;
# the runtime itself needs only the standard library.
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(TARGET Eigen3::Eigen)
  add_library(otg_eigen INTERFACE)
  add_library(otg::eigen ALIAS otg_eigen)
  target_link_libraries(otg_eigen INTERFACE otg_runtime Eigen3::Eigen)
  set_target_properties(otg_eigen PROPERTIES EXPORT_NAME eigen)
endif()
