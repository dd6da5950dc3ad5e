#pragma once
// The handlers of the routes in api_routes(); each parses, calls the store
// or the pool, and serialises.
#include <httplib.h>

#include "wecopt/server/api.hpp"

namespace wecopt::server::handlers {

using httplib::Request;
using httplib::Response;

void health(ApiContext& ctx, const Request& req, Response& res);

void create_study(ApiContext& ctx, const Request& req, Response& res);
void list_studies(ApiContext& ctx, const Request& req, Response& res);
void get_study(ApiContext& ctx, const Request& req, Response& res);
void list_study_cases(ApiContext& ctx, const Request& req, Response& res);
void cancel_study(ApiContext& ctx, const Request& req, Response& res);
void delete_study(ApiContext& ctx, const Request& req, Response& res);

void get_case(ApiContext& ctx, const Request& req, Response& res);
void list_series(ApiContext& ctx, const Request& req, Response& res);
void get_series(ApiContext& ctx, const Request& req, Response& res);
void list_snapshots(ApiContext& ctx, const Request& req, Response& res);
void get_snapshot(ApiContext& ctx, const Request& req, Response& res);
void get_artifact(ApiContext& ctx, const Request& req, Response& res);

void preview(ApiContext& ctx, const Request& req, Response& res);
void list_devices(ApiContext& ctx, const Request& req, Response& res);

}  // namespace wecopt::server::handlers
