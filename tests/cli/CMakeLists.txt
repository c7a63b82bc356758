# Tests of the otg command-line tool: they run the built binary (path passed as OTG_BINARY) on
# input files and stdin, and check its output lines and exit status.
if(NOT TARGET otg)
  return()
endif()

add_executable(otg_cli_tests
  otg_process.cpp
  solve_ok_test.cpp
  solve_errors_test.cpp
  usage_test.cpp
  tools_test.cpp
  simulate_test.cpp
  type4_reference_cli_test.cpp
  type4_paper_cli_test.cpp)
target_link_libraries(otg_cli_tests PRIVATE otg_cli GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(otg_cli_tests PRIVATE
  OTG_BINARY="$<TARGET_FILE:otg>"
  OTG_EXPECTED_VERSION="${PROJECT_VERSION}"
  OTG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OTG_TYPE4_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference")
add_dependencies(otg_cli_tests otg)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(otg_cli_tests PRIVATE -Wall -Wextra)
endif()
gtest_discover_tests(otg_cli_tests)
