#pragma once
// The study service: the store, the worker pool and the HTTP server, put
// together. start() recovers cases a dead server left running, starts the
// workers and begins listening; stop() closes the listener, then lets the
// running cases checkpoint and go back to the queue.
#include <memory>
#include <thread>

#include "wecopt/server/options.hpp"

namespace httplib {
class Server;
}

namespace wecopt::db {
class Store;
}

namespace wecopt::server {

class Executor;
class StudyEngine;
struct ApiContext;

class Service {
 public:
  explicit Service(ServiceOptions options);  // options with the pool sized
  ~Service();
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;

  // Returns the port listened on. Throws std::runtime_error when the
  // address cannot be bound.
  int start();
  void stop();

  const ServiceOptions& options() const { return options_; }

 private:
  void install_security_and_errors();

  ServiceOptions options_;
  std::unique_ptr<db::Store> store_;
  std::unique_ptr<Executor> pool_;
  std::unique_ptr<StudyEngine> studies_;
  std::unique_ptr<ApiContext> context_;
  std::unique_ptr<httplib::Server> http_;
  std::thread listener_;
  bool stopped_ = false;
};

}  // namespace wecopt::server
