foreach(name type2_paper_test type2_online_test type2_api_test no_allocation_test generator_test
             type2_online_property_test type4_context_test type4_slopes_test sync_test end_check_test
             type4_step2_motion_test type4_step1_solvers_test derived_memo_test)
  add_executable(otg_${name} ${name}.cpp)
  target_link_libraries(otg_${name} PRIVATE otg::runtime Boost::headers GTest::gtest_main)
  target_compile_options(otg_${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(otg_${name})
endforeach()

# Type IV: the reference durations of ../shared/reference (beside the clone; without the files the
# test is skipped with a message, or fails with OTG_REQUIRE_REFERENCE=1), the paper's examples, the
# online property.
foreach(name type4_reference_test type4_paper_test type4_online_property_test)
  add_executable(otg_${name} ${name}.cpp)
  # otg::verify: the trajectory checks (otg/verify/type4_trajectory_checks.hpp)
  target_link_libraries(otg_${name} PRIVATE otg::runtime otg::verify GTest::gtest_main)
  target_compile_options(otg_${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(otg_${name} PRIVATE
    OTG_TYPE4_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/../shared/reference")
  gtest_discover_tests(otg_${name} DISCOVERY_TIMEOUT 30)
endforeach()
# the paper's inputs (examples/paper_inputs.hpp) and the reference distribution (otg::verify)
target_include_directories(otg_type4_paper_test PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(otg_type2_online_property_test PRIVATE otg::verify)

# The container adapters and the optional Eigen support.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_executable(otg_adapters_test adapters_test.cpp)
target_link_libraries(otg_adapters_test PRIVATE otg::runtime Eigen3::Eigen GTest::gtest_main)
target_compile_options(otg_adapters_test PRIVATE -Wall -Wextra)
gtest_discover_tests(otg_adapters_test)
