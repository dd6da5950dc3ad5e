// `wecopt serve` on its own, so tests can SIGKILL a real server process.
#include "wecopt/server/serve.hpp"

int main(int argc, char** argv) { return wecopt::server::serve_main(argc - 1, argv + 1); }
