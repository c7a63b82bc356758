# otg::verify — oracles, random inputs and probes used by the property tests and `otg verify`.
find_package(rapidcheck REQUIRED)
find_package(Boost 1.74 REQUIRED)
add_library(otg_verify INTERFACE)
add_library(otg::verify ALIAS otg_verify)
target_include_directories(otg_verify INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(otg_verify INTERFACE otg::runtime rapidcheck Boost::headers)
