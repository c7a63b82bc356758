# Property tests. One process per binary, so that the edge counts of all properties add up.
# OTG_PROPERTY_SAMPLES sets the RapidCheck sample count per property (issue: >= 100000).
set(OTG_PROPERTY_SAMPLES 100000 CACHE STRING "random cases per property in the test run")
add_executable(otg_type2_properties type2_properties.cpp)
target_link_libraries(otg_type2_properties PRIVATE otg::verify rapidcheck_gtest GTest::gtest_main)
add_test(NAME type2_properties COMMAND otg_type2_properties)
set_tests_properties(type2_properties PROPERTIES
  ENVIRONMENT "RC_PARAMS=max_success=${OTG_PROPERTY_SAMPLES} seed=20261212 max_size=100"
  TIMEOUT 1200)
