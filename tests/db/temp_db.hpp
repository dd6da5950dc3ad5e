#pragma once
// A database file in a fresh temporary folder, removed after the test.
#include <filesystem>
#include <random>
#include <string>

namespace wecopt::db::test {

class TempDb {
 public:
  TempDb() {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() / ("wecopt-db-test-" + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  ~TempDb() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string path() const { return (dir_ / "test.db").string(); }

 private:
  std::filesystem::path dir_;
};

}  // namespace wecopt::db::test
