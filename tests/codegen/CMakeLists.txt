# Tests of otg-codegen: parser, validation, generation, staleness of the committed headers and
# compilation of the generated headers with double and Boost.Multiprecision.
if(NOT TARGET otg-codegen)
  message(STATUS "tests/codegen skipped: otg-codegen is not built (OTG_BUILD_TOOLS=OFF)")
  return()
endif()

set(_otg_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(_otg_warnings -Wall -Wextra)
endif()

add_executable(otg_codegen_tests
  test_expr.cpp
  test_sha256.cpp
  test_validate.cpp
  test_family.cpp
  test_cli.cpp)
target_link_libraries(otg_codegen_tests PRIVATE otg_codegen_lib nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_options(otg_codegen_tests PRIVATE ${_otg_warnings})
target_compile_definitions(otg_codegen_tests PRIVATE
  OTG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  OTG_CODEGEN_EXE="$<TARGET_FILE:otg-codegen>")
gtest_discover_tests(otg_codegen_tests TEST_PREFIX "codegen." DISCOVERY_TIMEOUT 30)

# The committed generated headers must compile cleanly and behave as the trees say.
add_executable(otg_codegen_generated_compile_tests test_generated_compile.cpp)
target_link_libraries(otg_codegen_generated_compile_tests PRIVATE otg::runtime Boost::headers GTest::gtest_main)
target_compile_options(otg_codegen_generated_compile_tests PRIVATE ${_otg_warnings})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(otg_codegen_generated_compile_tests PRIVATE -Werror)
endif()
gtest_discover_tests(otg_codegen_generated_compile_tests TEST_PREFIX "codegen." DISCOVERY_TIMEOUT 30)

# runtime/include/otg/generated/<family>/ must equal a fresh generation.
string(REPLACE ";" "," _otg_families "${OTG_TREE_FAMILIES}")
add_test(NAME generated_headers_up_to_date
  COMMAND ${CMAKE_COMMAND}
          -DOTG_CODEGEN=$<TARGET_FILE:otg-codegen>
          -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
          -DFAMILIES=${_otg_families}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fresh_generated
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
