#pragma once
// Runs a piece of the app in a forked child process, so a test can kill it or give it its own
// resource limits without touching the test process. The child reports "key=value" lines on a
// pipe; the parent reads them while the child runs.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <string>

namespace sins::reliability {

class ChildProcess {
 public:
  /// Forks; the child runs `body(report_fd)` and _exits with its return value.
  bool start(const std::function<int(int report_fd)>& body) {
    int fds[2];
    if (pipe(fds) != 0)
      return false;
    pid_ = fork();
    if (pid_ < 0)
      return false;
    if (pid_ == 0) {
      ::close(fds[0]);
      const int rc = body(fds[1]);
      ::close(fds[1]);
      _exit(rc);
    }
    ::close(fds[1]);
    read_fd_ = fds[0];
    return true;
  }

  /// Reads what is available (blocking until at least one line or EOF) and parses it.
  bool readSome() {
    char buf[4096];
    const ssize_t n = ::read(read_fd_, buf, sizeof buf);
    if (n <= 0)
      return false;
    pending_.append(buf, static_cast<std::size_t>(n));
    std::size_t nl;
    while ((nl = pending_.find('\n')) != std::string::npos) {
      const std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      const std::size_t eq = line.find('=');
      if (eq != std::string::npos)
        values_[line.substr(0, eq)] = line.substr(eq + 1);
    }
    return true;
  }
  /// Reads until the child closes the pipe.
  void readAll() {
    while (readSome()) {
    }
  }
  void kill(int sig) { ::kill(pid_, sig); }
  /// Waits for the child; returns its wait status.
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    if (read_fd_ >= 0)
      ::close(read_fd_);
    read_fd_ = -1;
    return status;
  }
  std::string value(const std::string& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? std::string() : it->second;
  }
  long long number(const std::string& key) const {
    const std::string v = value(key);
    return v.empty() ? -1 : std::stoll(v);
  }

 private:
  pid_t pid_ = -1;
  int read_fd_ = -1;
  std::string pending_;
  std::map<std::string, std::string> values_;
};

/// Child side: one "key=value" line on the report pipe.
inline void report(int fd, const std::string& key, const std::string& value) {
  const std::string line = key + "=" + value + "\n";
  [[maybe_unused]] const ssize_t n = ::write(fd, line.data(), line.size());
}
inline void report(int fd, const std::string& key, long long value) {
  report(fd, key, std::to_string(value));
}

}  // namespace sins::reliability
