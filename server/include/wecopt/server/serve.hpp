#pragma once
// `wecopt serve`: runs the study service until SIGINT or SIGTERM.
namespace wecopt::server {

// argv holds the arguments after "serve". Returns the process exit status.
int serve_main(int argc, char** argv);

}  // namespace wecopt::server
