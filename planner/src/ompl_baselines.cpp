// OMPL baselines: RRTConnect, RRT*, Informed RRT*, BIT*. They use core's
// exact footprint check for states and our swept RS check for motions:
// OMPL 1.5.2's default motion validation in the RS space skips metres on
// short moves (docs/architecture.md, "Facts about the dependencies"), so it is never used.
#include "ompl_baselines.hpp"

#include <chrono>
#include <mutex>
#include <optional>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "finish.hpp"

namespace parkstack::planner::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

core::Pose to_pose(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

class SweptMotionValidator : public ob::MotionValidator {
 public:
  SweptMotionValidator(const ob::SpaceInformationPtr& si, MotionChecker& motion)
      : ob::MotionValidator(si), motion_(motion) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const core::Pose a = to_pose(s1);
    const bool ok = motion_.piece_free(a, motion_.solve(a, to_pose(s2)));
    if (ok) ++valid_;
    else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    // Planners that ask where the motion stops (not the ones used here) get the start.
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      si_->copyState(last_valid.first, s1);
      last_valid.second = 0.0;
    }
    return ok;
  }

 private:
  MotionChecker& motion_;
};

// OMPL gives every RNG it creates (planners, samplers) a seed drawn from one
// process-global generator. Reseeding that generator before a run (measured:
// setSeed restarts the sequence even after RNGs exist, though OMPL logs an
// error) makes the run's RNGs the same whatever ran before; the lock keeps two
// runs in one process from drawing from it in turns.
std::unique_lock<std::mutex> seed_ompl(std::uint64_t seed) {
  static std::mutex mutex;
  std::unique_lock<std::mutex> lock(mutex);
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  // OMPL ignores a seed of 0; uint_fast32_t holds 64 bits here.
  ompl::RNG::setSeed(seed == 0 ? std::uint_fast32_t{0x9e3779b97f4a7c15u} : static_cast<std::uint_fast32_t>(seed));
  return lock;
}

ob::PlannerPtr make_planner(PlannerKind kind, const ob::SpaceInformationPtr& si) {
  switch (kind) {
    case PlannerKind::ompl_rrtconnect: return std::make_shared<og::RRTConnect>(si);
    case PlannerKind::ompl_rrtstar: return std::make_shared<og::RRTstar>(si);
    case PlannerKind::ompl_informed_rrtstar: return std::make_shared<og::InformedRRTstar>(si);
    case PlannerKind::ompl_bitstar: return std::make_shared<og::BITstar>(si);
    case PlannerKind::arrt:
    case PlannerKind::hybrid_astar:
    case PlannerKind::portfolio: break;
  }
  return nullptr;
}

}  // namespace

PlanResult plan_ompl(const core::Scenario& scenario, const PlannerOptions& o, const Budget& budget) {
  const auto ompl_lock = seed_ompl(o.seed);
  const auto start_time = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count(); };

  MotionChecker motion(scenario, o.sweep_step_m, o.rs);
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(scenario.car.min_turning_radius);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, scenario.bounds.x_min);
  bounds.setHigh(0, scenario.bounds.x_max);
  bounds.setLow(1, scenario.bounds.y_min);
  bounds.setHigh(1, scenario.bounds.y_max);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&motion](const ob::State* s) { return motion.pose_free(to_pose(s)); });
  si->setMotionValidator(std::make_shared<SweptMotionValidator>(si, motion));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  start->setXY(scenario.init.x, scenario.init.y);
  start->setYaw(scenario.init.heading);
  goal->setXY(scenario.goal.x, scenario.goal.y);
  goal->setYaw(scenario.goal.heading);
  // The RS distance to the goal bounds both GFDIST and GFANGLE * rho.
  pdef->setStartAndGoalStates(start, goal, o.goal_dist_m);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  std::optional<double> first_path_s;
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
        if (!first_path_s) first_path_s = elapsed();
      });

  ob::PlannerPtr planner = make_planner(o.planner, si);
  planner->setProblemDefinition(pdef);
  planner->setup();

  std::int64_t checks = 0;
  bool stopped_by_clock = false;
  // An iteration is a check of the termination condition that lets the planner go on.
  ob::PlannerTerminationCondition ptc([&] {
    if (!budget.count_left(checks)) return true;
    if (!o.anytime && pdef->hasExactSolution()) return true;
    if (!budget.clock_left()) return stopped_by_clock = true;
    ++checks;
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);

  PlanResult result;
  result.stats.iterations = checks;
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    if (!first_path_s) first_path_s = elapsed();
    const auto& geometric = *pdef->getSolutionPath()->as<og::PathGeometric>();
    PiecewisePath found;
    for (unsigned i = 1; i < static_cast<unsigned>(geometric.getStateCount()); ++i) {
      const core::Pose a = to_pose(geometric.getState(i - 1));
      found.push_back({a, motion.solve(a, to_pose(geometric.getState(i)))});
    }
    result.stats.time_to_first_path_s = first_path_s;
    finish_found(result, found, o, motion);
  }
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  result.stats.tree_size = static_cast<std::int64_t>(data.numVertices());
  result.stats.rs_solves = motion.rs_solves();
  result.stats.collision_checks = motion.collision_checks();
  result.stats.elapsed_s = elapsed();
  result.stats.stopped_by_clock = stopped_by_clock;
  return result;
}

}  // namespace parkstack::planner::detail
