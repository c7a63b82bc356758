// `otg solve`: calculate the trajectory of every problem of a JSON Lines stream.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "command.hpp"

namespace otg::cli {

int run_solve(std::span<const std::string_view> args, Streams io);

// The output line for the input line `text` (number `line_number`, counted from 1);
// `ok` tells whether it is a solution or an error.
std::string solve_line(std::string_view text, std::size_t line_number, bool& ok);

// The text of `otg solve --help` (solve_help.cpp).
std::string_view solve_help() noexcept;

}  // namespace otg::cli
