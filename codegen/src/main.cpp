// otg-codegen: validate tree families and generate C++ headers and Graphviz files.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "otg/codegen/emit_cpp.hpp"
#include "otg/codegen/emit_dot.hpp"
#include "otg/codegen/model.hpp"
#include "otg/codegen/write_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace otg::codegen;

constexpr const char* kUsage = R"(usage: otg-codegen [--check] [--out DIR] [--dot DIR] [--source-root DIR] FAMILY_DIR...

Validates the tree families (each FAMILY_DIR holds family.json and the tree files it lists,
see trees/FORMAT.md) and generates code from them.

options:
  --check            only validate; write nothing (the default when neither --out nor --dot is given)
  --out DIR          write the C++ headers to DIR/<family>/: profiles.hpp, tree_<name>.hpp, trees.hpp
  --dot DIR          write one Graphviz file per tree to DIR/<family>/<tree>.dot
  --source-root DIR  source paths in banners and messages are relative to DIR (default: the current
                     directory)
  -h, --help         print this help and exit

Every problem found is printed on its own line as "FILE: node ID: problem",
"FILE: field NAME: problem" or "FILE: problem". Nothing is written unless all families are valid.

exit status: 0 success, 1 validation or output errors, 2 usage errors
)";

struct Options {
  bool check = false;
  std::optional<fs::path> out;
  std::optional<fs::path> dot;
  fs::path source_root = ".";
  std::vector<fs::path> families;
};

struct UsageError {
  std::string message;
};

Options parse_arguments(int argc, char** argv, bool& help) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    bool has_value = false;
    if (auto eq = arg.find('='); arg.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      has_value = true;
    }
    auto take_value = [&]() -> fs::path {
      if (has_value) return value;
      if (i + 1 >= argc) throw UsageError{"option " + arg + " needs a directory argument"};
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") help = true;
    else if (arg == "--check" && !has_value) o.check = true;
    else if (arg == "--out") o.out = take_value();
    else if (arg == "--dot") o.dot = take_value();
    else if (arg == "--source-root") o.source_root = take_value();
    else if (arg == "--") {
      for (++i; i < argc; ++i) o.families.emplace_back(argv[i]);
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError{"unknown option '" + std::string(argv[i]) + "'"};
    } else {
      o.families.emplace_back(arg);
    }
  }
  if (help) return o;
  if (o.families.empty()) throw UsageError{"no FAMILY_DIR given"};
  if (o.check && (o.out || o.dot)) throw UsageError{"--check writes nothing and cannot be combined with --out or --dot"};
  return o;
}

int run(const Options& o) {
  Diagnostics diags;
  std::vector<Family> families;
  for (const fs::path& dir : o.families) {
    if (!fs::is_directory(dir)) {
      diags.push_back({display_path(dir, o.source_root), "", "not a directory"});
      continue;
    }
    families.push_back(load_checked_family(dir, o.source_root, diags));
  }
  for (const Diagnostic& d : diags) std::cerr << d.to_string() << "\n";
  if (!diags.empty()) {
    std::cerr << "otg-codegen: " << diags.size() << (diags.size() == 1 ? " error" : " errors") << "\n";
    return 1;
  }
  std::string error;
  for (const Family& f : families) {
    if (o.out && !write_files(*o.out, generate_headers(f), error)) break;
    if (o.dot && !write_files(*o.dot, generate_dot_files(f), error)) break;
  }
  if (!error.empty()) {
    std::cerr << "otg-codegen: " << error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool help = false;
  Options options;
  try {
    options = parse_arguments(argc, argv, help);
  } catch (const UsageError& e) {
    std::cerr << "otg-codegen: " << e.message << "\n" << "run 'otg-codegen --help' for usage\n";
    return 2;
  }
  if (help) {
    std::cout << kUsage;
    return 0;
  }
  return run(options);
}
