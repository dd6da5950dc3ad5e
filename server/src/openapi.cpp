// The OpenAPI 3 document, written from the route table the server registers.
#include "wecopt/server/api.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::server {
namespace {

const char* status_text(int s) {
  switch (s) {
    case 200: return "OK";
    case 201: return "Created";
    case 204: return "No content";
    case 400: return "Bad input: errors[] names each field and what is allowed";
    case 401: return "Missing or wrong bearer token";
    case 404: return "No such study, case, series or snapshot";
    case 409: return "The case has not finished; its results are not readable yet";
    case 413: return "Body larger than the server accepts";
    case 422: return "Idempotency-Key already used for a different body";
    default: return "";
  }
}

}  // namespace

nlohmann::json openapi_document(const std::vector<Route>& routes) {
  const nlohmann::json error_schema = {
      {"type", "object"},
      {"properties",
       {{"error", {{"type", "string"}}},
        {"errors",
         {{"type", "array"},
          {"items",
           {{"type", "object"},
            {"properties", {{"field", {{"type", "string"}}}, {"message", {{"type", "string"}}}}}}}}}}}};
  nlohmann::json paths = nlohmann::json::object();
  for (const Route& r : routes) {
    nlohmann::json op = {{"summary", r.summary}, {"operationId", r.method + " " + r.path}};
    nlohmann::json params = nlohmann::json::array();
    for (const Parameter& p : r.parameters)
      params.push_back({{"name", p.name},
                        {"in", p.in},
                        {"required", p.required || p.in == "path"},
                        {"description", p.description},
                        {"schema", {{"type", p.type}}}});
    if (!params.empty()) op["parameters"] = params;
    if (r.takes_json_body)
      op["requestBody"] = {{"required", true},
                           {"content", {{"application/json", {{"schema", {{"type", "object"}}}}}}}};
    nlohmann::json responses = nlohmann::json::object();
    for (int s : r.statuses) {
      nlohmann::json resp = {{"description", status_text(s)}};
      if (s >= 400)
        resp["content"]["application/json"]["schema"] = error_schema;
      else if (s != 204 && r.success_type == "application/json")
        resp["content"]["application/json"]["schema"] = {{"type", "object"}};
      else if (s != 204)
        resp["content"][r.success_type]["schema"] = {{"type", "string"}};
      responses[std::to_string(s)] = resp;
    }
    responses["401"] = {{"description", status_text(401)}};
    op["responses"] = responses;
    std::string method = r.method;
    for (char& ch : method) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    paths[r.path][method] = op;
  }
  paths["/openapi.json"]["get"] = {{"summary", "This document"},
                                   {"responses", {{"200", {{"description", "OK"}}}}}};
  return {{"openapi", "3.0.3"},
          {"info",
           {{"title", "wecopt study service"},
            {"version", "1"},
            {"description", std::string("Solver ") + solver_version()}}},
          {"servers", {{{"url", api_prefix}}}},
          {"components",
           {{"securitySchemes", {{"bearer", {{"type", "http"}, {"scheme", "bearer"}}}}}}},
          {"security", {{{"bearer", nlohmann::json::array()}}}},
          {"paths", paths}};
}

}  // namespace wecopt::server
