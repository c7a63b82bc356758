# otg::runtime — the embeddable, header-only library (standard library only).
add_library(otg_runtime INTERFACE)
add_library(otg::runtime ALIAS otg_runtime)
target_compile_features(otg_runtime INTERFACE cxx_std_20)
target_include_directories(otg_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(otg_runtime PROPERTIES EXPORT_NAME runtime)
# The arithmetic the verifier checks is the arithmetic a controller runs: no fused multiply-add
# contraction. GCC contracts a * b + c into one fma in GNU modes (CMake's default -std=gnu++20)
# wherever the target has an FMA unit (-march=native, -mfma). That rounds differently: with
# -march=native every one of 10000 6-DOF benchmark trajectories came out different in its last
# bits (t_sync by up to 2.3e-13 s), and the decisions next to the trees' surfaces, which the
# verifier checks at the roundings of the build it runs, are taken on those bits. ISO modes and
# targets without FMA (x86-64's baseline) are unchanged by it; std::fma calls stay exact.
target_compile_options(otg_runtime INTERFACE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)

# otg::eigen — otg::runtime plus Eigen 3.4, for <otg/eigen.hpp>. Defined only if Eigen is found;
# the runtime itself needs only the standard library.
find_package(Eigen3 3.4 QUIET NO_MODULE)
if(TARGET Eigen3::Eigen)
  add_library(otg_eigen INTERFACE)
  add_library(otg::eigen ALIAS otg_eigen)
  target_link_libraries(otg_eigen INTERFACE otg_runtime Eigen3::Eigen)
  set_target_properties(otg_eigen PROPERTIES EXPORT_NAME eigen)
endif()
