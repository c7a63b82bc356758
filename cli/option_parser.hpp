// A small parser for "--name VALUE", "--name=VALUE" and flags, shared by the tool commands.
#pragma once

#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace otg::cli {

class OptionParser {
 public:
  OptionParser(std::string_view command, std::span<const std::string_view> args, std::ostream& err)
      : command_(command), args_(args), err_(err) {}

  // Walks the arguments; for each one calls `on_option(name, value)` for options listed in
  // `with_value` (value required), `on_option(name, "")` for flags in `flags`, and collects the
  // rest as positional arguments. Returns false (and prints why) on an unknown option or a
  // missing value.
  template <class OnOption>
  bool parse(std::span<const std::string_view> with_value, std::span<const std::string_view> flags,
             OnOption&& on_option) {
    for (std::size_t i = 0; i < args_.size(); ++i) {
      std::string_view a = args_[i];
      if (a == "--") {
        for (++i; i < args_.size(); ++i) positional_.emplace_back(args_[i]);
        break;
      }
      if (!a.starts_with("-") || a == "-") {
        positional_.emplace_back(a);
        continue;
      }
      std::string_view name = a, value;
      bool inline_value = false;
      if (const auto eq = a.find('='); eq != std::string_view::npos) {
        name = a.substr(0, eq);
        value = a.substr(eq + 1);
        inline_value = true;
      }
      if (contains(flags, name) && !inline_value) {
        if (!on_option(name, std::string_view{})) return false;
      } else if (contains(with_value, name)) {
        if (!inline_value) {
          if (i + 1 >= args_.size()) return fail("option " + std::string(name) + " needs a value");
          value = args_[++i];
        }
        if (!on_option(name, value)) return false;
      } else {
        return fail("unknown option '" + std::string(a) + "'");
      }
    }
    return true;
  }

  const std::vector<std::string>& positional() const { return positional_; }

  bool fail(const std::string& message) {
    err_ << "otg " << command_ << ": " << message << "\nRun 'otg " << command_
         << " --help' for the options.\n";
    return false;
  }

 private:
  static bool contains(std::span<const std::string_view> list, std::string_view x) {
    for (auto s : list)
      if (s == x) return true;
    return false;
  }
  std::string_view command_;
  std::span<const std::string_view> args_;
  std::ostream& err_;
  std::vector<std::string> positional_;
};

}  // namespace otg::cli
