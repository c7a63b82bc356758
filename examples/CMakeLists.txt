# The paper's examples; the main job (README) runs them and keeps their plots.
include(${PROJECT_SOURCE_DIR}/reports/svg_plot.cmake)
add_executable(otg_example_fig06 fig06_type2.cpp)
target_link_libraries(otg_example_fig06 PRIVATE otg::runtime otg_svg_plot)
add_executable(otg_example_fig17 fig17_type4.cpp)
target_link_libraries(otg_example_fig17 PRIVATE otg::runtime otg_svg_plot)
add_executable(otg_example_fig19 fig19_type4.cpp)
target_link_libraries(otg_example_fig19 PRIVATE otg::runtime otg_svg_plot)
