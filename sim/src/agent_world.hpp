#pragma once
// The moving part of a closed-loop run: the agents, moved on the simulation's
// clock and probed against the ego car, and the car's sensors. Present only in
// a scenario with agents; without them the closed loop runs as it always did.
#include <cstdint>
#include <optional>
#include <vector>

#include "parkstack/controller/tracker.hpp"
#include "parkstack/sim/agents.hpp"
#include "parkstack/sim/closed_loop.hpp"
#include "parkstack/sim/sensors.hpp"
#include "parkstack/sim/world.hpp"

namespace parkstack::sim::detail {

class AgentWorld {
 public:
  AgentWorld(const core::Scenario& scenario, const SimParams& params, World& world);

  /// Gives the tracker the car's sensors and the map they are read against.
  void equip(controller::Tracker& tracker) const;
  /// The latency from an echo to the command that reacts to it (s).
  double sensing_latency_s(double dt_s, double actuation_delay_s) const;

  /// Time t (s), the ego at its true pose in `gear`: moves the agents and
  /// measures them against the ego; one sample per agent.
  std::vector<AgentSample> move(double t_s, const core::Pose& ego, int gear);
  /// The echoes reaching the car at step k (time t), from its true pose.
  std::vector<core::RangeReturn> sense(std::int64_t k, double t_s, const core::Pose& ego);

  /// The rays of each sensor's latest firing, one list; and whether any fired at step k.
  std::vector<CastRay> rays() const;
  bool fired_at(std::int64_t k) const { return sensors_.fires_at(k); }
  /// The first agent the ego touched, if any.
  std::optional<std::size_t> touched() const { return touched_; }
  /// Each agent's outcome over the rows of a run that ended at `end_s`.
  std::vector<AgentOutcome> outcomes(const std::vector<std::vector<AgentSample>>& rows, double dt_s, double end_s,
                                     bool agent_contact) const;

 private:
  const core::Scenario& scenario_;
  const SimParams& params_;
  World& world_;
  AgentDirector director_;
  SensorSimulator sensors_;
  std::optional<std::size_t> touched_;
};

}  // namespace parkstack::sim::detail
