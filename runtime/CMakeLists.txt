# otg::runtime — the embeddable, header-only library (standard library only).
add_library(otg_runtime INTERFACE)
add_library(otg::runtime ALIAS otg_runtime)
target_compile_features(otg_runtime INTERFACE cxx_std_20)
target_include_directories(otg_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(otg_runtime PROPERTIES EXPORT_NAME runtime)
