#include "read_json.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "otg/codegen/sha256.hpp"

namespace otg::codegen {
namespace {

// Parser callback that records every key repeated within one object, as
// "field TOP: 'K' appears twice in 'INNER' ..." (TOP: the top-level field it is inside, INNER: the
// key of the innermost object or array) or, at the top level, "field 'K' appears twice".
class DuplicateKeys {
 public:
  DuplicateKeys(const std::string& display, Diagnostics& diags) : display_(display), diags_(diags) {}

  bool operator()(int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        stack_.push_back({event == Json::parse_event_t::object_start, child_name(), {}});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!stack_.empty()) stack_.pop_back();
        break;
      case Json::parse_event_t::key:
        if (!stack_.empty() && parsed.is_string()) key(parsed.get<std::string>());
        break;
      case Json::parse_event_t::value:
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object = true;
    std::string name;  // key this object or array is the value of ("" for the root)
    std::set<std::string> keys;
  };

  // Name of a value that starts now: the pending key in an object, the array's name in an array.
  std::string child_name() const {
    if (stack_.empty()) return "";
    return stack_.back().object ? pending_ : stack_.back().name;
  }

  void key(const std::string& k) {
    pending_ = k;
    if (stack_.back().keys.insert(k).second) return;
    if (stack_.size() == 1) {
      diags_.push_back({display_, "", "field '" + k + "' appears twice"});
      return;
    }
    diags_.push_back({display_, "field " + stack_[1].name,
                      "'" + k + "' appears twice in '" + stack_.back().name + "' (a JSON object must not repeat a key)"});
  }

  const std::string& display_;
  Diagnostics& diags_;
  std::vector<Frame> stack_;
  std::string pending_;
};

}  // namespace

bool read_json(const std::filesystem::path& path, const std::string& display, Diagnostics& diags, Json& out,
               std::string& sha) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags.push_back({display, "", "cannot open file"});
    return false;
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  std::string text = bytes.str();
  sha = sha256_hex(text);
  Diagnostics duplicates;
  try {
    out = Json::parse(text, DuplicateKeys(display, duplicates));
  } catch (const nlohmann::json::parse_error& e) {
    diags.push_back({display, "", std::string("invalid JSON: ") + e.what()});
    return false;
  }
  diags.insert(diags.end(), duplicates.begin(), duplicates.end());
  return true;
}

}  // namespace otg::codegen
