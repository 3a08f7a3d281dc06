#pragma once
// The scenario's agents as the simulation moves them: each waits for its
// trigger (core/agents.hpp), then follows its waypoints on the simulation's clock.
#include <optional>
#include <vector>

#include "parkstack/core/agents.hpp"

namespace parkstack::sim {

class AgentDirector {
 public:
  explicit AgentDirector(std::vector<core::Agent> agents);

  /// The ego at time t (s): starts each agent whose trigger holds for the first time
  /// (it moves from t + its delay on).
  void update(double t_s, const core::Pose& ego, int gear);
  /// Agent i at time t.
  core::AgentState state(std::size_t i, double t_s) const;
  /// When agent i started moving (none: its trigger never held).
  std::optional<double> start_s(std::size_t i) const { return start_s_[i]; }
  const std::vector<core::Agent>& agents() const { return agents_; }

 private:
  std::vector<core::Agent> agents_;
  std::vector<std::optional<double>> start_s_;
};

}  // namespace parkstack::sim
