// SIGINT / SIGTERM during a run: the first asks the time loop to stop after the current step (it
// then writes a checkpoint, a final frame and the summary); a second one ends the process at once,
// with the signal's default action.

#include "RunOutput.hpp"

#include <csignal>

namespace spsph::setup {

namespace {

volatile std::sig_atomic_t pending_signal = 0;

extern "C" void on_stop_signal(int signal) {
  if (pending_signal != 0) {  // the second one: give up at once
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  pending_signal = signal;
}

}  // namespace

StopSignals::StopSignals() {
  pending_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  pending_signal = 0;
}

int StopSignals::received() const { return pending_signal; }

}  // namespace spsph::setup
