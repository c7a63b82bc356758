# Property tests. One process per binary, so that the edge counts of all properties add up.
# OTG_PROPERTY_SAMPLES sets the RapidCheck sample count per property (issue: >= 100000).
set(OTG_PROPERTY_SAMPLES 100000 CACHE STRING "random cases per property in the test run")
add_executable(otg_type2_properties type2_properties.cpp)
target_link_libraries(otg_type2_properties PRIVATE otg::verify rapidcheck_gtest GTest::gtest_main)
add_test(NAME type2_properties COMMAND otg_type2_properties)
set_tests_properties(type2_properties PROPERTIES
  ENVIRONMENT "RC_PARAMS=max_success=${OTG_PROPERTY_SAMPLES} seed=20261212 max_size=100"
  TIMEOUT 1200)

# Type IV oracle against the reference durations in shared/reference (beside the clone; without the
# files the reference tests are skipped with a message, or fail with OTG_REQUIRE_REFERENCE=1).
add_executable(otg_type4_oracle_test type4_oracle_test.cpp)
target_link_libraries(otg_type4_oracle_test PRIVATE otg::verify GTest::gtest_main)
target_compile_definitions(otg_type4_oracle_test PRIVATE
  OTG_TYPE4_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference")
add_test(NAME type4_oracle COMMAND otg_type4_oracle_test)
set_tests_properties(type4_oracle PROPERTIES TIMEOUT 600)

# Type IV Step 1 properties (a)-(d) on the distribution of verify/TYPE4_INPUTS.md. CI size: each
# case costs ~50 us (trees and the long-double oracle), more where the oracle is rerun in
# cpp_bin_float_50; 30000 cases per property take ~5 s on one core (more while cases fail: a
# failure is shrunk).
set(OTG_TYPE4_PROPERTY_SAMPLES 30000 CACHE STRING "random cases per Type IV property in the test run")
add_executable(otg_type4_step1_properties type4_step1_properties_test.cpp)
target_link_libraries(otg_type4_step1_properties PRIVATE otg::verify rapidcheck_gtest GTest::gtest_main)
target_compile_options(otg_type4_step1_properties PRIVATE -Wall -Wextra)
add_test(NAME type4_step1_properties COMMAND otg_type4_step1_properties)
set_tests_properties(type4_step1_properties PROPERTIES
  ENVIRONMENT "RC_PARAMS=max_success=${OTG_TYPE4_PROPERTY_SAMPLES} seed=20261213 max_size=100"
  # (the same properties passed a 1.01e6-case run, trees/type4/README.md "Known limits")
  TIMEOUT 300)

# Type IV Step 2 properties (a)-(e) (type4_step2_properties_test.cpp): tree 2 against the
# fixed-duration oracle, and synchronization through otg::calculate. CI size: ~2000 cases per
# property (a case costs ~0.1 ms: Step 1, Step 2 and the long-double fixed-duration oracle; a sync
# case up to ~1 ms), a few seconds in all.
set(OTG_TYPE4_STEP2_SAMPLES 2000 CACHE STRING "random cases per Type IV Step 2 property in the test run")
add_executable(otg_type4_step2_properties type4_step2_properties_test.cpp)
target_link_libraries(otg_type4_step2_properties PRIVATE otg::verify rapidcheck_gtest GTest::gtest_main)
target_compile_options(otg_type4_step2_properties PRIVATE -Wall -Wextra)
add_test(NAME type4_step2_properties COMMAND otg_type4_step2_properties)
set_tests_properties(type4_step2_properties PROPERTIES
  ENVIRONMENT "RC_PARAMS=max_success=${OTG_TYPE4_STEP2_SAMPLES} seed=20261217 max_size=100"
  TIMEOUT 300)

# Type IV Step 1 on fixed problems the properties once failed, and the fixed-duration oracle.
add_executable(otg_type4_step1_cases_test type4_step1_cases_test.cpp)
target_link_libraries(otg_type4_step1_cases_test PRIVATE otg::verify GTest::gtest_main)
target_compile_options(otg_type4_step1_cases_test PRIVATE -Wall -Wextra)
add_test(NAME type4_step1_cases COMMAND otg_type4_step1_cases_test)

add_executable(otg_type4_sync_cases_test type4_sync_cases_test.cpp)
target_link_libraries(otg_type4_sync_cases_test PRIVATE otg::verify GTest::gtest_main)
target_compile_options(otg_type4_sync_cases_test PRIVATE -Wall -Wextra)
add_test(NAME type4_sync_cases COMMAND otg_type4_sync_cases_test)

# The forward-integration checker of the segments as data: it fails on hand-built bad
# trajectories and passes otg::calculate's on random Type II and Type IV problems.
add_executable(otg_forward_check_test forward_check_test.cpp)
target_link_libraries(otg_forward_check_test PRIVATE otg::verify GTest::gtest_main)
target_compile_options(otg_forward_check_test PRIVATE -Wall -Wextra)
add_test(NAME forward_check COMMAND otg_forward_check_test)

# The tree interpreter against the generated code (bitwise), and the mutation test machinery.
add_executable(otg_interpreter_test interpreter_test.cpp)
target_link_libraries(otg_interpreter_test PRIVATE otg::verify otg_tree_interpreter GTest::gtest_main)
target_compile_definitions(otg_interpreter_test PRIVATE
  OTG_TREES_DIR="${PROJECT_SOURCE_DIR}/trees/type2" OTG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(otg_interpreter_test PRIVATE -Wall -Wextra)
add_test(NAME interpreter_differential COMMAND otg_interpreter_test)
set_tests_properties(interpreter_differential PROPERTIES TIMEOUT 600)

add_executable(otg_mutants_test mutants_test.cpp)
target_link_libraries(otg_mutants_test PRIVATE otg_verify_run GTest::gtest_main)
target_compile_definitions(otg_mutants_test PRIVATE
  OTG_TREES_DIR="${PROJECT_SOURCE_DIR}/trees/type2" OTG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(otg_mutants_test PRIVATE -Wall -Wextra)
add_test(NAME mutants COMMAND otg_mutants_test)
set_tests_properties(mutants PROPERTIES TIMEOUT 300)
if(TARGET otg)
  # `otg verify --mutants` end to end on one node's mutants (exit 0: all killed), and its help
  add_test(NAME cli_verify_mutants_subset
           COMMAND otg verify --mutants --mutant-filter 2.004 --samples 300 --quiet --output
                   ${CMAKE_CURRENT_BINARY_DIR}/mutants-subset.json)
  set_tests_properties(cli_verify_mutants_subset PROPERTIES TIMEOUT 120)
  # the full mutation run (issue: every mutant killed except the equivalent ones in
  # verify/MUTANTS.md): exit 0 only then
  add_test(NAME cli_verify_mutants_full
           COMMAND otg verify --mutants --seed 1 --quiet --output
                   ${CMAKE_CURRENT_BINARY_DIR}/mutants-full.json)
  set_tests_properties(cli_verify_mutants_full PROPERTIES TIMEOUT 600)
  # replaying one case of a check (the command every failure of a result carries)
  add_test(NAME cli_verify_replay_case
           COMMAND otg verify --replay step2_outside --case
                   "{\"input\":{\"current_position\":[50],\"current_velocity\":[80],\"target_position\":[300],\"target_velocity\":[70],\"max_velocity\":[1000],\"max_acceleration\":[20]},\"choice\":3,\"u\":0.5}")
  set_tests_properties(cli_verify_replay_case PROPERTIES PASS_REGULAR_EXPRESSION "\"failed\":false")
  add_test(NAME cli_verify_replay_needs_case COMMAND otg verify --replay step1_oracle)
  set_tests_properties(cli_verify_replay_needs_case PROPERTIES WILL_FAIL ON)
  add_test(NAME cli_verify_help_mentions_mutants COMMAND otg verify --help)
  set_tests_properties(cli_verify_help_mentions_mutants PROPERTIES PASS_REGULAR_EXPRESSION "--mutants")
endif()

# Type II in the DOF's own units: scale invariance and the whole-domain reproducers.
add_executable(otg_type2_units_test type2_units_test.cpp)
target_link_libraries(otg_type2_units_test PRIVATE otg::verify rapidcheck_gtest GTest::gtest_main)
target_compile_options(otg_type2_units_test PRIVATE -Wall -Wextra)
gtest_discover_tests(otg_type2_units_test
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=${OTG_PROPERTY_SAMPLES} seed=20261224 max_size=100")

# Type IV in the DOF's own units: scale invariance (Step 1, Step 2, the every-cycle online loop)
# and the reproducers of the jerk-limit ratios.
add_executable(otg_type4_units_test type4_units_test.cpp)
target_link_libraries(otg_type4_units_test PRIVATE otg::verify rapidcheck_gtest GTest::gtest_main)
target_compile_options(otg_type4_units_test PRIVATE -Wall -Wextra)
gtest_discover_tests(otg_type4_units_test
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=${OTG_PROPERTY_SAMPLES} seed=20261224 max_size=100")

# The tree interpreter on family type4 (family functions included) against the generated code.
add_executable(otg_type4_interpreter_test type4_interpreter_test.cpp)
target_link_libraries(otg_type4_interpreter_test PRIVATE otg::verify otg_tree_interpreter GTest::gtest_main)
target_compile_definitions(otg_type4_interpreter_test PRIVATE
  OTG_TYPE4_TREES_DIR="${PROJECT_SOURCE_DIR}/trees/type4" OTG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(otg_type4_interpreter_test PRIVATE -Wall -Wextra)
add_test(NAME type4_interpreter_differential COMMAND otg_type4_interpreter_test)
set_tests_properties(type4_interpreter_differential PROPERTIES TIMEOUT 600)

add_executable(otg_type4_mutants_test type4_mutants_test.cpp)
target_link_libraries(otg_type4_mutants_test PRIVATE otg_verify_run GTest::gtest_main)
target_compile_definitions(otg_type4_mutants_test PRIVATE
  OTG_TYPE4_TREES_DIR="${PROJECT_SOURCE_DIR}/trees/type4" OTG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(otg_type4_mutants_test PRIVATE -Wall -Wextra)
add_test(NAME type4_mutants COMMAND otg_type4_mutants_test)
set_tests_properties(type4_mutants PROPERTIES TIMEOUT 600)
