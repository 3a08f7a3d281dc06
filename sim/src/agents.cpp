#include "parkstack/sim/agents.hpp"

#include <utility>

namespace parkstack::sim {

AgentDirector::AgentDirector(std::vector<core::Agent> agents)
    : agents_(std::move(agents)), start_s_(agents_.size()) {
  // A time trigger is known in advance: exactly its time, not the first step after it.
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (agents_[i].trigger.kind == core::AgentTrigger::Kind::time)
      start_s_[i] = agents_[i].trigger.time_s + agents_[i].trigger.delay_s;
}

void AgentDirector::update(double t_s, const core::Pose& ego, int gear) {
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (!start_s_[i] && core::trigger_holds(agents_[i].trigger, t_s, ego, gear))
      start_s_[i] = t_s + agents_[i].trigger.delay_s;
}

core::AgentState AgentDirector::state(std::size_t i, double t_s) const {
  return core::agent_state(agents_[i], start_s_[i] ? t_s - *start_s_[i] : -1.0);
}

}  // namespace parkstack::sim
