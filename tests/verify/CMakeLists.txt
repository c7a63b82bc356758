# Property tests. One process per binary, so that the edge counts of all properties add up.
# OTG_PROPERTY_SAMPLES sets the RapidCheck sample count per property (issue: >= 100000).
set(OTG_PROPERTY_SAMPLES 100000 CACHE STRING "random cases per property in the test run")
add_executable(otg_type2_properties type2_properties.cpp)
target_link_libraries(otg_type2_properties PRIVATE otg::verify rapidcheck_gtest GTest::gtest_main)
add_test(NAME type2_properties COMMAND otg_type2_properties)
set_tests_properties(type2_properties PROPERTIES
  ENVIRONMENT "RC_PARAMS=max_success=${OTG_PROPERTY_SAMPLES} seed=20261212 max_size=100"
  TIMEOUT 1200)

# Type IV oracle against the reference durations in shared/reference (beside the clone; the test
# fails, with a message, when the files are missing).
add_executable(otg_type4_oracle_test type4_oracle_test.cpp)
target_link_libraries(otg_type4_oracle_test PRIVATE otg::verify GTest::gtest_main)
target_compile_definitions(otg_type4_oracle_test PRIVATE
  OTG_TYPE4_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference")
add_test(NAME type4_oracle COMMAND otg_type4_oracle_test)
set_tests_properties(type4_oracle PROPERTIES TIMEOUT 600)
