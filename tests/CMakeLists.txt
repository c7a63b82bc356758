find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(Boost 1.74 REQUIRED)
include(GoogleTest)

add_subdirectory(codegen)
add_subdirectory(runtime)
add_subdirectory(verify)
add_subdirectory(cli)
