# otg::verify — oracles, random inputs and probes used by the property tests and `otg verify`.
find_package(rapidcheck REQUIRED)
find_package(Boost 1.74 REQUIRED)
add_library(otg_verify INTERFACE)
add_library(otg::verify ALIAS otg_verify)
target_include_directories(otg_verify INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(otg_verify INTERFACE otg::runtime rapidcheck Boost::headers)

# The tree interpreter (include/otg/verify/interpreter.hpp): evaluates a validated tree model of
# otg-codegen with the semantics of the generated code.
add_library(otg_tree_interpreter STATIC src/interpreter.cpp)
add_library(otg::tree_interpreter ALIAS otg_tree_interpreter)
target_include_directories(otg_tree_interpreter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(otg_tree_interpreter PUBLIC otg::runtime otg_codegen_lib)
target_compile_options(otg_tree_interpreter PRIVATE -Wall -Wextra)

# The runner behind `otg verify` (checks on a budget, result document; type2 and type4) and
# `otg verify --mutants` (type2).
find_package(Threads REQUIRED)
add_library(otg_verify_run STATIC src/run.cpp src/mutants.cpp src/steering.cpp src/type4_run.cpp
            src/type4_steering.cpp src/type4_directed.cpp)
target_include_directories(otg_verify_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(otg_verify_run PUBLIC otg::verify otg_tree_interpreter nlohmann_json::nlohmann_json
                      Threads::Threads)
target_compile_definitions(otg_verify_run PRIVATE OTG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(otg_verify_run PRIVATE -Wall -Wextra)
