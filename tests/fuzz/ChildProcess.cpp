#include "ChildProcess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace spsph::fuzz {

namespace {

using Clock = std::chrono::steady_clock;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// In the child: redirect, limit, exec. Never returns.
[[noreturn]] void exec_child(const Command& c, const Limits& limits) {
  const int out = open(c.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = open(c.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out < 0 || err < 0) _exit(126);
  dup2(out, STDOUT_FILENO);
  dup2(err, STDERR_FILENO);
  const int null = open("/dev/null", O_RDONLY);
  if (null >= 0) dup2(null, STDIN_FILENO);
  if (limits.address_space_bytes > 0) {
    const rlimit as{limits.address_space_bytes, limits.address_space_bytes};
    setrlimit(RLIMIT_AS, &as);
  }
  const rlimit no_core{0, 0};  // a crash is reported by its signal; no core files in the build tree
  setrlimit(RLIMIT_CORE, &no_core);
  std::vector<char*> argv;
  for (const auto& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::perror("execv");
  _exit(127);
}

struct Running {
  std::size_t index;
  Clock::time_point start;
  bool killed = false;
};

}  // namespace

void run_all(const std::vector<Command>& commands, int jobs, const Limits& limits,
             const std::function<void(std::size_t, const Outcome&)>& done) {
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  while (next < commands.size() || !running.empty()) {
    while (next < commands.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("fork failed");
      if (pid == 0) exec_child(commands[next], limits);
      running[pid] = {next, Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const Command& c = commands[it->second.index];
      Outcome o;
      o.seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
      o.timed_out = it->second.killed;
      if (WIFEXITED(status)) o.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
      o.out = read_file(c.stdout_path);
      o.err = read_file(c.stderr_path);
      const std::size_t index = it->second.index;
      running.erase(it);
      done(index, o);
      continue;
    }
    const auto now = Clock::now();
    for (auto& [child, r] : running)
      if (!r.killed && now - r.start > limits.wall) {
        kill(child, SIGKILL);
        r.killed = true;
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace spsph::fuzz
