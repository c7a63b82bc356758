# otg::verify — oracles, random inputs and probes used by the property tests and `otg verify`.
find_package(rapidcheck REQUIRED)
find_package(Boost 1.74 REQUIRED)
add_library(otg_verify INTERFACE)
add_library(otg::verify ALIAS otg_verify)
target_include_directories(otg_verify INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(otg_verify INTERFACE otg::runtime rapidcheck Boost::headers)

# The runner behind `otg verify` (checks on a budget, result document).
add_library(otg_verify_run STATIC src/run.cpp)
target_include_directories(otg_verify_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(otg_verify_run PUBLIC otg::verify nlohmann_json::nlohmann_json)
target_compile_options(otg_verify_run PRIVATE -Wall -Wextra)
