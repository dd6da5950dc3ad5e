#pragma once
// SHA-256 (FIPS 180-4), for case hashes and artifact checksums.
#include <cstdint>
#include <string>
#include <string_view>

namespace wecopt {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  void update(std::string_view s) { update(s.data(), s.size()); }
  std::string hex_digest();  // finishes the hash

 private:
  void block(const std::uint8_t* p);
  std::uint32_t h_[8];
  std::uint8_t buf_[64];
  std::size_t used_ = 0;
  std::uint64_t bits_ = 0;
};

std::string sha256_hex(std::string_view data);
std::string sha256_file(const std::string& path);  // throws std::runtime_error

}  // namespace wecopt
