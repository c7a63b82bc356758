# otg — the command-line tool. otg_cli holds everything but main() so that tests can call the
# subcommands in-process. A new subcommand: add its sources here and one line to the command
# table in main.cpp.
add_library(otg_cli STATIC
  line_error.cpp
  problem_json.cpp
  result_json.cpp
  solve.cpp
  solve_help.cpp
  simulate.cpp
  simulate_help.cpp
  simulate_scenario.cpp
  verify_cmd.cpp
  report_cmd.cpp)
include(${PROJECT_SOURCE_DIR}/reports/svg_plot.cmake)
target_include_directories(otg_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(otg_cli PUBLIC otg::runtime nlohmann_json::nlohmann_json otg_verify_run
                      otg_reports otg_svg_plot)

add_executable(otg main.cpp)
set_target_properties(otg PROPERTIES OUTPUT_NAME otg)
target_link_libraries(otg PRIVATE otg_cli)
target_compile_definitions(otg PRIVATE OTG_VERSION="${PROJECT_VERSION}")

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(otg_cli PRIVATE -Wall -Wextra -Wpedantic)
  target_compile_options(otg PRIVATE -Wall -Wextra -Wpedantic)
endif()

if(OTG_INSTALL)
  install(TARGETS otg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
