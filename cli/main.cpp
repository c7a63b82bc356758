// otg — command-line front end of the trajectory generator. Dispatches to a subcommand.
#include <iostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <otg/tree_support.hpp>

#include "command.hpp"
#include "simulate.hpp"
#include "solve.hpp"
#include "tool_commands.hpp"

#ifndef OTG_VERSION
#define OTG_VERSION "unknown"
#endif

namespace otg::cli {
namespace {

// One line per subcommand.
constexpr Command kCommands[] = {
    {"solve", "calculate the trajectory of every problem of a JSON Lines stream", run_solve,
     solve_help},
    {"simulate", "run the online loop for a scenario with events, write CSV, summary, plot",
     run_simulate, simulate_help},
    {"verify", "run the checks of a tree family on random inputs, write the result", run_verify,
     verify_help},
    {"report", "merge verification results, write the HTML report with tree drawings",
     run_report, report_help},
    {"plot-tree", "draw a tree with Graphviz, optionally with edge coverage", run_plot_tree,
     plot_tree_help},
};

const Command* find_command(std::string_view name) {
  for (const Command& c : kCommands)
    if (c.name == name) return &c;
  return nullptr;
}

void print_usage(std::ostream& os) {
  os << "Usage: otg <command> [options]\n"
        "       otg help [<command>]\n"
        "       otg --help | --version\n";
}

void print_overview(std::ostream& os) {
  os << "otg " OTG_VERSION " - online trajectory generation with decision trees as data\n\n";
  print_usage(os);
  os << "\nCommands:\n";
  for (const Command& c : kCommands) {
    os << "  " << c.name;
    for (std::size_t n = c.name.size(); n < 12; ++n) os << ' ';
    os << c.summary << '\n';
  }
  os << "\nOptions:\n"
        "  -h, --help     print this help (with every command's help below) and exit\n"
        "  --version      print the version and exit\n"
        "\nRun 'otg <command> --help' for the help of one command.\n"
        "\nExit status: 0 success; 1 some input had an error (reported in the output);\n"
        "2 usage error (unknown command or option, unreadable file).\n";
}

void print_full_help(std::ostream& os) {
  print_overview(os);
  for (const Command& c : kCommands)
    os << "\n" << std::string(72, '=') << "\notg " << c.name << "\n\n" << c.help();
}

int run(std::span<const std::string_view> args, Streams io) {
  if (args.empty()) {
    print_usage(io.err);
    io.err << "Run 'otg --help' for the commands.\n";
    return kExitUsage;
  }
  const std::string_view first = args[0];
  if (first == "-h" || first == "--help") {
    print_full_help(io.out);
    return kExitOk;
  }
  if (first == "--version") {
    io.out << "otg " OTG_VERSION " (tree format " << otg::kTreeFormatVersion << ")\n";
    return kExitOk;
  }
  if (first == "help") {
    if (args.size() == 1) {
      print_full_help(io.out);
      return kExitOk;
    }
    if (const Command* c = find_command(args[1])) {
      io.out << c->help();
      return kExitOk;
    }
    io.err << "otg: unknown command '" << args[1] << "'\nRun 'otg --help' for the commands.\n";
    return kExitUsage;
  }
  if (const Command* c = find_command(first)) return c->run(args.subspan(1), io);
  io.err << "otg: " << (first.starts_with("-") ? "unknown option '" : "unknown command '")
         << first << "'\nRun 'otg --help' for the commands.\n";
  return kExitUsage;
}

}  // namespace
}  // namespace otg::cli

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  const std::vector<std::string_view> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  return otg::cli::run(args, {std::cin, std::cout, std::cerr});
}
