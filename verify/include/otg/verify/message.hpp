// The failure messages of the verifier's checks: the arguments streamed in order, numbers with
// 17 significant digits (they read back as the same double).
#pragma once

#include <sstream>
#include <string>

namespace otg::verify {

template <class... A>
std::string message(const A&... a) {
  std::ostringstream s;
  s.precision(17);
  (s << ... << a);
  return s.str();
}

}  // namespace otg::verify
