#pragma once
// Reads one JSON object of a study with validation: every field read is
// checked against its allowed range, every problem is collected with its
// JSON-pointer path, and fields nobody read are reported as unknown.
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/optimizer/study_error.hpp"

namespace wecopt::opt {

class SpecReader {
 public:
  // `errors` is shared by a reader and the readers of its sub-objects.
  SpecReader(const nlohmann::json& object, std::string path, std::vector<FieldError>& errors);

  const std::string& path() const { return path_; }
  std::string child(const std::string& key) const { return path_ + "/" + key; }
  bool has(const std::string& key) const;
  // The raw value (nullptr when absent); marks the key as read.
  const nlohmann::json* raw(const std::string& key);

  // A number in [lo, hi]; `fallback` when absent (nullopt: required).
  double number(const std::string& key, std::optional<double> fallback, double lo, double hi);
  std::optional<double> optional_number(const std::string& key, double lo, double hi);
  long integer(const std::string& key, std::optional<long> fallback, long lo, long hi);
  std::string string(const std::string& key, std::optional<std::string> fallback,
                     const std::vector<std::string>& allowed = {});
  std::vector<double> numbers(const std::string& key, std::size_t min_count, std::size_t max_count);

  // A sub-object, or an array of sub-objects, each read by `visit`.
  void object(const std::string& key, bool required, const std::function<void(SpecReader&)>& visit);
  void array(const std::string& key, bool required, std::size_t min_count,
             const std::function<void(SpecReader&, std::size_t)>& visit);

  void fail(const std::string& key, const std::string& message);
  // The shared list, for checks that name fields outside this object.
  std::vector<FieldError>& errors() { return errors_; }
  // Reports every key of the object that was never read.
  void finish();

 private:
  const nlohmann::json& obj_;
  std::string path_;
  std::vector<FieldError>& errors_;
  std::set<std::string> read_;
};

// A number as a user wrote it: 3.3, not 3.300000.
std::string number_text(double x);

// "a, b or c", for messages that list what is allowed.
std::string join_alternatives(const std::vector<std::string>& names);

}  // namespace wecopt::opt
