# otg_svg_plot — the header-only SVG chart writer <otg/svg_plot.hpp>, used by the examples and by
# `otg simulate`. Included from examples/ and cli/ (either may be built without the other).
include_guard(GLOBAL)
add_library(otg_svg_plot INTERFACE)
target_include_directories(otg_svg_plot INTERFACE ${CMAKE_CURRENT_LIST_DIR}/include)
