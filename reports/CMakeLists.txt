# otg_reports — merging verification results, tree drawings with coverage, the HTML report.
add_library(otg_reports STATIC src/merge.cpp src/plot.cpp src/html.cpp)
target_include_directories(otg_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
include(${PROJECT_SOURCE_DIR}/reports/svg_plot.cmake)
target_link_libraries(otg_reports PUBLIC otg_codegen_lib nlohmann_json::nlohmann_json otg_svg_plot)
target_compile_options(otg_reports PRIVATE -Wall -Wextra)
