#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace wecopt::opt {

// One bad field of a study: where it is (a JSON pointer such as
// "/variables/1/max"), and what is wrong with it, with the allowed range.
struct FieldError {
  std::string field;
  std::string message;
};

// A study that cannot be run. Carries every bad field found, so a user
// fixes them all in one go; what() holds them as "field: message" lines.
class StudyError : public std::runtime_error {
 public:
  explicit StudyError(std::vector<FieldError> errors);
  const std::vector<FieldError>& errors() const { return errors_; }

 private:
  std::vector<FieldError> errors_;
};

}  // namespace wecopt::opt
