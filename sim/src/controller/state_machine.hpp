// The per-actor state machine that selects which control laws are active (the paper's
// Figure 3 for running; stand uses one too). It records every transition for the cache.
#pragma once

#include <string>
#include <vector>

#include "athletics/sim_cache.hpp"

namespace athletics::sim {

class StateMachine {
 public:
  StateMachine(std::vector<std::string> stateNames, int initialState)
      : names_(std::move(stateNames)), current_(initialState) {}

  int current() const { return current_; }
  const std::string& currentName() const { return names_[current_]; }
  const std::vector<std::string>& names() const { return names_; }
  double enteredAt() const { return enteredAt_; }
  double timeInState(double now) const { return now - enteredAt_; }
  const std::vector<StateEvent>& events() const { return events_; }

  // Moves to `next` at `time` and records the event; a transition to the current state is a no-op.
  void transition(int next, double time) {
    if (next == current_) return;
    events_.push_back({time, names_[current_], names_[next]});
    current_ = next;
    enteredAt_ = time;
  }

 private:
  std::vector<std::string> names_;
  int current_;
  double enteredAt_ = 0;
  std::vector<StateEvent> events_;
};

}  // namespace athletics::sim
