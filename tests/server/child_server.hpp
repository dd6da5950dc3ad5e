#pragma once
// `wecopt serve` as a child process (the test-only binary linking
// wecopt_server), started on a free port, so a test can SIGKILL it.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace wecopt::server::test {

class ChildServer {
 public:
  explicit ChildServer(std::vector<std::string> args) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      std::vector<std::string> all = {WECOPT_TEST_SERVE_BINARY};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    stdout_ = fdopen(out[0], "r");
    // The first line says where it listens.
    char line[512];
    if (!std::fgets(line, sizeof line, stdout_)) throw std::runtime_error("server printed nothing");
    std::smatch m;
    const std::string s = line;
    if (!std::regex_search(s, m, std::regex(R"(listening on http://[^:]+:(\d+))")))
      throw std::runtime_error("unexpected first line: " + s);
    port_ = std::stoi(m[1]);
  }
  ~ChildServer() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (stdout_) std::fclose(stdout_);
  }
  int port() const { return port_; }
  // Sends `sig` and returns the exit status (or 128 + signal).
  int signal_and_wait(int sig) {
    kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  int port_ = 0;
};

}  // namespace wecopt::server::test
