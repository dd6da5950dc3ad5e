#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace wecopt {

// One bad field of a case: where it is (a JSON pointer such as
// "/walls/0/polyline"), and what is wrong with it, with the allowed range.
struct FieldError {
  std::string field;
  std::string message;
};

// A case (or a section of one) that cannot be simulated. Carries every bad
// field found, so a user fixes them all in one go.
class CaseError : public std::runtime_error {
 public:
  explicit CaseError(std::vector<FieldError> errors);
  const std::vector<FieldError>& errors() const { return errors_; }

 private:
  std::vector<FieldError> errors_;
};

// Formats errors as "field: message" lines.
std::string format_errors(const std::vector<FieldError>& errors);

// A run that went wrong while stepping: the step, the time and the cause.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(long step, double time, const std::string& cause);
  long step() const { return step_; }
  double time() const { return time_; }

 private:
  long step_;
  double time_;
};

// A run stopped on request (cancel or shutdown), not because it failed.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace wecopt
