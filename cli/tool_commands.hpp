// `otg verify`, `otg report` and `otg plot-tree`: the verification tools.
#pragma once

#include <span>
#include <string_view>

#include "command.hpp"

namespace otg::cli {

int run_verify(std::span<const std::string_view> args, Streams io);
std::string_view verify_help() noexcept;

int run_report(std::span<const std::string_view> args, Streams io);
std::string_view report_help() noexcept;

int run_plot_tree(std::span<const std::string_view> args, Streams io);
std::string_view plot_tree_help() noexcept;

}  // namespace otg::cli
