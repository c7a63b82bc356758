// SHA-256 (FIPS 180-4), used for the source hashes in generated banners.
#pragma once

#include <string>
#include <string_view>

namespace otg::codegen {

// Lower-case hex digest of the bytes, equal to what `sha256sum` prints.
std::string sha256_hex(std::string_view bytes);

}  // namespace otg::codegen
