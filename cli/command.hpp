// What every subcommand of `otg` is: a name, a one-line summary, a function that runs it and
// its help text.
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

namespace otg::cli {

// Exit status of `otg` and of every subcommand.
inline constexpr int kExitOk = 0;          // every input was processed without error
inline constexpr int kExitLineErrors = 1;  // at least one input (line) had an error
inline constexpr int kExitUsage = 2;       // usage error: bad option, unreadable file, ...

// The streams a subcommand uses by default (stdin, stdout, stderr in `otg`; string streams in
// unit tests).
struct Streams {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
};

// `args` are the arguments after the subcommand's name.
using RunFn = int (*)(std::span<const std::string_view> args, Streams io);

// The text of `otg NAME --help`.
using HelpFn = std::string_view (*)() noexcept;

struct Command {
  std::string_view name;
  std::string_view summary;  // one line, for `otg --help`
  RunFn run;
  HelpFn help;
};

}  // namespace otg::cli
