#pragma once
// A submitted study, validated: the same case validation as the CLI
// (parse_case), with every bad field named by its JSON pointer in the
// request body, e.g. "/cases/2/dx".
//
//   {"name": "...", "description": "...", "kind": "list", "cases": [case, ...]}
//
// `kind` is "list" for now; sweeps and optimisations add their kinds here,
// each expanding into the cases it needs.
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wecopt/db/records.hpp"
#include "wecopt/solver/error.hpp"

namespace wecopt::server {

class RequestError : public std::runtime_error {
 public:
  explicit RequestError(std::vector<FieldError> errors)
      : std::runtime_error("bad request"), errors_(std::move(errors)) {}
  const std::vector<FieldError>& errors() const { return errors_; }

 private:
  std::vector<FieldError> errors_;
};

struct StudyLimits {
  int max_cases = 10000;
  std::size_t max_name_length = 200;
};

// Throws RequestError. The result carries no idempotency key yet.
db::NewStudy parse_study_request(const nlohmann::json& body, const StudyLimits& limits);

}  // namespace wecopt::server
