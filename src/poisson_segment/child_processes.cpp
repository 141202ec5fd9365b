// SPDX-License-Identifier: GPL-3.0-or-later

#include "child_processes.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace poisson_segment {

namespace {

using Clock = std::chrono::steady_clock;

// The self-pipe: the signal handler writes a byte to wake the poll; SIGINT and SIGTERM also set
// the stop flag.
int wake_write_fd = -1;
volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_signal(int signal)
{
  const int saved_errno = errno;
  if(signal != SIGCHLD) stop_signal = signal;
  const char byte = 0;
  [[maybe_unused]] const ssize_t written = ::write(wake_write_fd, &byte, 1);
  errno = saved_errno;
}

// The handlers of the run, and the ones they replace, restored at its end.
class Signal_handlers
{
public:
  Signal_handlers()
  {
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_NOCLDSTOP; // no SA_RESTART: poll returns on a signal
    for(std::size_t k = 0; k < count; ++k) sigaction(signals[k], &action, &m_previous[k]);
  }
  ~Signal_handlers() { restore(); }
  void restore()
  {
    for(std::size_t k = 0; k < count; ++k) sigaction(signals[k], &m_previous[k], nullptr);
  }

private:
  static constexpr std::size_t count = 3;
  static constexpr int signals[count] = {SIGINT, SIGTERM, SIGCHLD};
  struct sigaction m_previous[count];
};

void write_all(int fd, const std::string& data)
{
  for(std::size_t done = 0; done < data.size();) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if(n < 0 && errno == EINTR) continue;
    if(n <= 0) return; // the parent is gone: nothing to tell
    done += static_cast<std::size_t>(n);
  }
}

// Appends what `fd` has to `data`; false at its end (the child closed it).
bool read_available(int fd, std::string& data)
{
  char buffer[65536];
  for(;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if(n > 0) data.append(buffer, static_cast<std::size_t>(n));
    else if(n == 0) return false;
    else if(errno == EINTR) continue;
    else return errno == EAGAIN || errno == EWOULDBLOCK;
  }
}

// The job's message is sent as "<length>\n<message>": complete only if all of it arrived.
std::string framed(const std::string& message) { return std::to_string(message.size()) + '\n' + message; }

bool unframe(const std::string& data, std::string& message)
{
  const std::size_t newline = data.find('\n');
  if(newline == std::string::npos || newline == 0 || newline > 20) return false;
  char* end = nullptr;
  const unsigned long long length = std::strtoull(data.c_str(), &end, 10);
  if(end != data.c_str() + newline || data.size() - newline - 1 != length) return false;
  message = data.substr(newline + 1);
  return true;
}

struct Running_child
{
  std::size_t index = 0;
  pid_t pid = -1;
  int fd = -1; // the read end of the child's pipe, -1 once at its end
  std::string data;
  Clock::time_point start;
  enum class Killed { NO, FOR_TIMEOUT, FOR_STOP } killed = Killed::NO;
};

Child_outcome outcome_of(const Running_child& child, int status, const rusage& usage)
{
  Child_outcome o;
  o.seconds = std::chrono::duration<double>(Clock::now() - child.start).count();
  o.peak_memory_mb = usage.ru_maxrss / 1024.0; // kilobytes on Linux
  if(WIFEXITED(status) && WEXITSTATUS(status) == 0 && unframe(child.data, o.message)) {
    o.end = Child_outcome::End::FINISHED; // even if a kill came too late to matter
    return o;
  }
  o.message.clear();
  const bool stop_by_signal = WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM);
  if(child.killed == Running_child::Killed::FOR_TIMEOUT)
    o.end = Child_outcome::End::TIMED_OUT;
  else if(child.killed == Running_child::Killed::FOR_STOP || (stop_signal != 0 && stop_by_signal))
    o.end = Child_outcome::End::INTERRUPTED; // a terminal's ^C reaches the children too
  else {
    o.end = Child_outcome::End::CRASHED;
    if(WIFSIGNALED(status)) o.signal = WTERMSIG(status);
    else if(WIFEXITED(status)) o.exit_status = WEXITSTATUS(status);
  }
  return o;
}

} // namespace

std::string signal_name(int signal)
{
  const char* abbreviation = sigabbrev_np(signal);
  return abbreviation != nullptr ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal);
}

namespace {

// A crashed job's outcome: it never ran (no pipe, no fork).
Child_outcome not_started()
{
  Child_outcome o;
  o.end = Child_outcome::End::CRASHED;
  o.exit_status = -1;
  return o;
}

// Forks a child for job `index`: it runs `job` and writes its message, framed, to its pipe; the
// parent's copies of the other pipes (`wake`, `running`) are closed in it. The child joins
// `running`, or `finished` hears at once that it could not start.
void start_child(std::size_t index, const int wake[2], Signal_handlers& handlers, std::vector<Running_child>& running,
                 const std::function<std::string(std::size_t)>& job,
                 const std::function<void(std::size_t, const Child_outcome&)>& finished)
{
  int channel[2];
  if(::pipe2(channel, O_CLOEXEC) != 0) {
    finished(index, not_started());
    return;
  }
  std::cout.flush(); // what is buffered would be written twice
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if(pid == 0) {
    handlers.restore();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    ::close(wake[0]);
    ::close(wake[1]);
    ::close(channel[0]);
    for(const Running_child& other : running)
      if(other.fd >= 0) ::close(other.fd);
    std::string message;
    try {
      message = job(index);
    } catch(...) {
      std::_Exit(70); // the job reports its own errors; reaching here is a crash
    }
    write_all(channel[1], framed(message));
    ::close(channel[1]);
    std::exit(0); // not _Exit: the leak checker of a sanitized build runs at exit
  }
  ::close(channel[1]);
  if(pid < 0) {
    ::close(channel[0]);
    finished(index, not_started());
    return;
  }
  ::fcntl(channel[0], F_SETFL, O_NONBLOCK);
  Running_child child;
  child.index = index;
  child.pid = pid;
  child.fd = channel[0];
  child.start = Clock::now();
  running.push_back(std::move(child));
}

// How long poll() may wait: until the first running child's time is up, -1 (for ever) without
// a timeout.
int poll_timeout_ms(const std::vector<Running_child>& running, double timeout_seconds)
{
  int wait_ms = -1;
  if(timeout_seconds > 0)
    for(const Running_child& child : running)
      if(child.killed == Running_child::Killed::NO) {
        const double left = timeout_seconds - std::chrono::duration<double>(Clock::now() - child.start).count();
        const int ms = left <= 0 ? 0 : static_cast<int>(std::ceil(left * 1000));
        wait_ms = wait_ms < 0 ? ms : (std::min)(wait_ms, ms);
      }
  return wait_ms;
}

// Reads what the children wrote, and kills those past the timeout or all of them on a stop.
void read_or_kill(std::vector<Running_child>& running, double timeout_seconds)
{
  for(Running_child& child : running) {
    if(child.fd >= 0 && !read_available(child.fd, child.data)) {
      ::close(child.fd);
      child.fd = -1;
    }
    const bool too_long =
        timeout_seconds > 0 && std::chrono::duration<double>(Clock::now() - child.start).count() >= timeout_seconds;
    if(child.killed == Running_child::Killed::NO && (stop_signal != 0 || too_long)) {
      ::kill(child.pid, SIGKILL);
      child.killed = stop_signal != 0 ? Running_child::Killed::FOR_STOP : Running_child::Killed::FOR_TIMEOUT;
    }
  }
}

// Reaps the children that ended, with the rest of their messages, and tells `finished`.
void reap_ended(std::vector<Running_child>& running,
                const std::function<void(std::size_t, const Child_outcome&)>& finished)
{
  for(std::size_t k = 0; k < running.size();) {
    Running_child& child = running[k];
    int status = 0;
    rusage usage{};
    if(::wait4(child.pid, &status, WNOHANG, &usage) != child.pid) {
      ++k;
      continue;
    }
    if(child.fd >= 0) { // the child is gone: the rest of its message is in the pipe
      for(int tries = 0; tries < 10 && read_available(child.fd, child.data); ++tries) {
        pollfd rest{child.fd, POLLIN, 0};
        ::poll(&rest, 1, 100);
      }
      ::close(child.fd);
    }
    const Child_outcome o = outcome_of(child, status, usage);
    const std::size_t index = child.index;
    running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
    finished(index, o);
  }
}

} // namespace

int run_in_child_processes(const std::vector<std::size_t>& order, int jobs, double timeout_seconds,
                           const std::function<std::string(std::size_t)>& job,
                           const std::function<void(std::size_t, const Child_outcome&)>& finished)
{
  int wake[2];
  if(::pipe2(wake, O_CLOEXEC | O_NONBLOCK) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  wake_write_fd = wake[1];
  stop_signal = 0;
  Signal_handlers handlers;
  std::vector<Running_child> running;
  std::size_t next = 0;
  for(;;) {
    while(stop_signal == 0 && running.size() < static_cast<std::size_t>(jobs) && next < order.size())
      start_child(order[next++], wake, handlers, running, job, finished);
    if(running.empty()) break;
    std::vector<pollfd> fds{{wake[0], POLLIN, 0}};
    for(const Running_child& child : running)
      if(child.fd >= 0) fds.push_back({child.fd, POLLIN, 0});
    ::poll(fds.data(), fds.size(), poll_timeout_ms(running, timeout_seconds)); // EINTR: a signal, handled below
    std::string ignored;
    read_available(wake[0], ignored);
    read_or_kill(running, timeout_seconds);
    reap_ended(running, finished);
  }
  handlers.restore();
  ::close(wake[0]);
  ::close(wake[1]);
  wake_write_fd = -1;
  return stop_signal;
}

} // namespace poisson_segment
