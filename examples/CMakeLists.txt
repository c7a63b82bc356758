# The paper's examples; the main job (README) runs them and keeps their plots.
add_executable(otg_example_fig06 fig06_type2.cpp)
target_link_libraries(otg_example_fig06 PRIVATE otg::runtime)
