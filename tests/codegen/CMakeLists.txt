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
  test_functions.cpp
  test_family.cpp
  test_family_parts.cpp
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

# Family functions end to end: headers generated at build time from the fixture family
# fixtures/fntest (trees that call family functions) compile against a context implementing them.
set(_otg_fn_fixture ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/fntest)
set(_otg_fn_include ${CMAKE_CURRENT_BINARY_DIR}/fixture_generated)
set(_otg_fn_headers)
foreach(_name profiles.hpp tree_1a.hpp tree_2.hpp trees.hpp)
  list(APPEND _otg_fn_headers ${_otg_fn_include}/otg/generated/fntest/${_name})
endforeach()
add_custom_command(
  OUTPUT ${_otg_fn_headers}
  COMMAND otg-codegen --source-root ${PROJECT_SOURCE_DIR} --out ${_otg_fn_include}/otg/generated ${_otg_fn_fixture}
  DEPENDS otg-codegen ${_otg_fn_fixture}/family.json ${_otg_fn_fixture}/1A.json ${_otg_fn_fixture}/2.json
  COMMENT "Generating the fntest fixture headers (family functions)"
  VERBATIM)
add_executable(otg_codegen_generated_functions_tests test_generated_functions.cpp ${_otg_fn_headers})
target_include_directories(otg_codegen_generated_functions_tests PRIVATE ${_otg_fn_include})
target_link_libraries(otg_codegen_generated_functions_tests PRIVATE otg::runtime Boost::headers GTest::gtest_main)
target_compile_options(otg_codegen_generated_functions_tests PRIVATE ${_otg_warnings})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(otg_codegen_generated_functions_tests PRIVATE -Werror)
endif()
gtest_discover_tests(otg_codegen_generated_functions_tests TEST_PREFIX "codegen." DISCOVERY_TIMEOUT 30)
# A context without one of the family's functions: the generated static_assert names the family
# file and every function (the compilation is expected to fail with that message).
add_test(NAME codegen_reports_a_missing_family_function
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/runtime/include
                 -I${_otg_fn_include} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/missing_function.cpp)
set_tests_properties(codegen_reports_a_missing_family_function PROPERTIES
  PASS_REGULAR_EXPRESSION "the context must implement every family function of tests/codegen/fixtures/fntest/family.json: reach_dist\\(vc\\), change_dist\\(vj, vk\\)")

# runtime/include/otg/generated/<family>/ must equal a fresh generation.
string(REPLACE ";" "," _otg_families "${OTG_TREE_FAMILIES}")
add_test(NAME generated_headers_up_to_date
  COMMAND ${CMAKE_COMMAND}
          -DOTG_CODEGEN=$<TARGET_FILE:otg-codegen>
          -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}
          -DFAMILIES=${_otg_families}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fresh_generated
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)

# Every tree file names its schema and is valid against trees/schema/ (JSON Schema 2020-12, with
# Python's jsonschema: Debian python3-jsonschema, installed by .ci/deps.sh); a fixture with a
# missing $schema, an unknown field and an unknown `computes` is rejected with all three named.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME trees_match_schema
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/validate_trees_schema.py ${PROJECT_SOURCE_DIR})
  add_test(NAME trees_schema_rejects_a_bad_tree
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/validate_trees_schema.py ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/schema_bad)
  set_tests_properties(trees_schema_rejects_a_bad_tree PROPERTIES
                       PASS_REGULAR_EXPRESSION "field \\$schema is null.*\n.*'colour' was unexpected.*\n.*'t_max' is not one of.*\n1 tree files checked against .*, 3 problems")
else()
  message(WARNING "otg: no Python 3 interpreter: the tree schema tests are not run")
endif()
