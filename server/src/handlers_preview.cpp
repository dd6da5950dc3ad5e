#include "handlers.hpp"

#include "wecopt/server/http_io.hpp"
#include "wecopt/solver/case.hpp"
#include "wecopt/solver/error.hpp"
#include "wecopt/solver/geometry_svg.hpp"

namespace wecopt::server::handlers {

// The case is validated by the same parse_case a submitted study's cases
// go through, so a preview that draws is a case the server would accept.
void preview(ApiContext&, const Request& req, Response& res) {
  nlohmann::json body;
  try {
    body = nlohmann::json::parse(req.body);
  } catch (const nlohmann::json::parse_error& e) {
    return reply_errors(res, 400, "the body is not JSON", {{"", e.what()}});
  }
  try {
    const Case c = parse_case(body);
    res.set_content(geometry_svg(c), "image/svg+xml");
  } catch (const CaseError& e) {
    reply_errors(res, 400, "the case has errors", e.errors());
  }
}

}  // namespace wecopt::server::handlers
