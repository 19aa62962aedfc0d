#include "backend/stop_signals.h"

#include <semaphore.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <mutex>

#include "chitin/sim/simulation.h"

namespace chitin::backend {
namespace {

// Shared with the signal handler: lock-free atomics and a semaphore
// (sem_post is async-signal-safe).
std::atomic<bool> g_stop{false};
std::atomic<int> g_count{0};
std::atomic<int> g_first{0};
std::atomic<int> g_last{0};
std::atomic<bool> g_quit{false};
sem_t g_wake;

std::mutex g_simulation_mutex;
sim::Simulation* g_simulation = nullptr;  // guarded by g_simulation_mutex

extern "C" void onStopSignal(int signal) {
  const int saved_errno = errno;
  int expected = 0;
  g_first.compare_exchange_strong(expected, signal);
  g_last.store(signal);
  g_stop.store(true);
  g_count.fetch_add(1);
  sem_post(&g_wake);
  errno = saved_errno;
}

void say(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  const ssize_t ignored = ::write(STDERR_FILENO, text, n);
  (void)ignored;
}

/// Waits for a post, at most `seconds` (< 0: without a limit). True when posted.
bool waitForSignal(double seconds) {
  if (seconds < 0) {
    while (sem_wait(&g_wake) != 0 && errno == EINTR) {
    }
    return true;
  }
  timespec deadline{};
  clock_gettime(CLOCK_REALTIME, &deadline);
  deadline.tv_sec += static_cast<time_t>(seconds);
  int rc;
  while ((rc = sem_timedwait(&g_wake, &deadline)) != 0 && errno == EINTR) {
  }
  return rc == 0;
}

[[noreturn]] void stopAtOnce() {
  bool flushed = true;
  {
    std::lock_guard<std::mutex> lock(g_simulation_mutex);
    if (g_simulation != nullptr) flushed = g_simulation->flushCompleteLogRows();
  }
  say(flushed ? "\nchitin: stopped at once by a second signal; the logs keep every complete row\n"
              : "\nchitin: stopped at once by a second signal; a log could not be written to the end\n");
  std::_Exit(128 + g_last.load());
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  g_count.store(0);
  g_first.store(0);
  g_last.store(0);
  g_quit.store(false);
  sem_init(&g_wake, 0, 0);
  previous_int_ = std::signal(SIGINT, onStopSignal);
  previous_term_ = std::signal(SIGTERM, onStopSignal);
  previous_xfsz_ = std::signal(SIGXFSZ, SIG_IGN);
  thread_ = std::thread([this] { watchdog(); });
}

StopSignals::~StopSignals() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
  std::signal(SIGXFSZ, previous_xfsz_);
  g_quit.store(true);
  sem_post(&g_wake);
  thread_.join();
  sem_destroy(&g_wake);
}

const std::atomic<bool>& StopSignals::flag() const { return g_stop; }

int StopSignals::exitStatus() const {
  const int signal = g_first.load();
  return signal == 0 ? 0 : 128 + signal;
}

void StopSignals::watch(sim::Simulation* simulation) {
  std::lock_guard<std::mutex> lock(g_simulation_mutex);
  g_simulation = simulation;
}

void StopSignals::watchdog() {
  bool noted = false;
  for (;;) {
    // Each post is one signal (or the destructor): a second signal ends the
    // process; one that is not followed by the run's end within a second
    // gets the note.
    const bool posted = waitForSignal(g_count.load() == 1 && !noted ? 1.0 : -1);
    if (g_quit.load()) return;
    if (g_count.load() >= 2) stopAtOnce();
    if (!posted) {
      say("\nchitin: stopping after the current tick; send the signal again (Ctrl-C) to stop at once\n");
      noted = true;
    }
  }
}

}  // namespace chitin::backend
