#include "wecopt/server/study_request.hpp"

#include "wecopt/db/sha256.hpp"
#include "wecopt/solver/case.hpp"

namespace wecopt::server {
namespace {

const std::vector<std::string> kinds = {"list"};

db::NewCase read_case(const nlohmann::json& j, std::size_t i, std::vector<FieldError>& errors) {
  const std::string at = "/cases/" + std::to_string(i);
  if (!j.is_object()) {
    errors.push_back({at, "must be a case object (see studies/cases/*.json)"});
    return {};
  }
  try {
    const Case c = parse_case(j);
    db::NewCase out;
    out.name = c.name;
    out.case_json = c.canonical;
    out.case_hash = canonical_hash(c.canonical);
    out.end_time = c.end_time;
    return out;
  } catch (const CaseError& e) {
    for (const FieldError& f : e.errors()) errors.push_back({at + f.field, f.message});
  }
  return {};
}

}  // namespace

db::NewStudy parse_study_request(const nlohmann::json& body, const StudyLimits& limits) {
  std::vector<FieldError> errors;
  if (!body.is_object())
    throw RequestError(
        std::vector<FieldError>{{"", "must be a JSON object with \"name\" and \"cases\""}});
  db::NewStudy s;
  for (const auto& [key, value] : body.items())
    if (key != "name" && key != "description" && key != "kind" && key != "cases")
      errors.push_back({"/" + key, "is not a study field (allowed: name, description, kind, cases)"});

  if (!body.contains("name")) {
    errors.push_back({"/name", "is required: a string of 1 to " +
                                   std::to_string(limits.max_name_length) + " characters"});
  } else if (const auto& n = body["name"];
             !n.is_string() || n.get<std::string>().empty() ||
             n.get<std::string>().size() > limits.max_name_length) {
    errors.push_back({"/name", "must be a string of 1 to " + std::to_string(limits.max_name_length) +
                                   " characters"});
  } else {
    s.name = n.get<std::string>();
  }
  if (body.contains("description") && !body["description"].is_string())
    errors.push_back({"/description", "must be a string"});

  s.kind = "list";
  if (body.contains("kind")) {
    const auto& k = body["kind"];
    if (!k.is_string() || k.get<std::string>() != "list")
      errors.push_back({"/kind", "must be \"list\" (a named list of cases); a sweep or an "
                                 "optimisation names a \"device\" and a \"method\" instead"});
  }

  if (!body.contains("cases")) {
    errors.push_back({"/cases", "is required: a list of 1 to " + std::to_string(limits.max_cases) +
                                    " cases"});
  } else if (const auto& cases = body["cases"];
             !cases.is_array() || cases.empty() ||
             cases.size() > static_cast<std::size_t>(limits.max_cases)) {
    errors.push_back({"/cases", "must be a list of 1 to " + std::to_string(limits.max_cases) +
                                    " cases"});
  } else {
    for (std::size_t i = 0; i < cases.size(); ++i) s.cases.push_back(read_case(cases[i], i, errors));
  }
  if (!errors.empty()) throw RequestError(std::move(errors));

  // The cases live in the cases table; the spec keeps the rest.
  s.spec = body;
  s.spec.erase("cases");
  s.request_hash = db::sha256_hex(body.dump());
  return s;
}

}  // namespace wecopt::server
