#pragma once
// SHA-256 (FIPS 180-4) as lowercase hex, for artifact checksums and for
// recognising a resubmitted request body.
#include <string>
#include <string_view>

namespace wecopt::db {

std::string sha256_hex(std::string_view bytes);
// Streams the file; throws std::runtime_error when it cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace wecopt::db
