#include "otg/codegen/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace otg::codegen {

std::size_t edit_distance(std::string_view a, std::string_view b, bool ignore_case) {
  auto same = [ignore_case](char x, char y) {
    if (!ignore_case) return x == y;
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string_view closest_name(std::string_view name, const std::vector<std::string_view>& known, std::size_t below,
                              bool ignore_case) {
  std::string_view best;
  std::size_t best_d = below;
  for (std::string_view k : known) {
    const std::size_t d = edit_distance(name, k, ignore_case);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

std::string did_you_mean_text(const std::string& name, const std::vector<std::string>& known) {
  if (name.size() < 3) return "";
  const std::vector<std::string_view> views(known.begin(), known.end());
  const std::string_view best = closest_name(name, views, std::max<std::size_t>(1, name.size() / 3) + 1, true);
  return best.empty() ? "" : "; did you mean '" + std::string(best) + "'?";
}

}  // namespace otg::codegen
