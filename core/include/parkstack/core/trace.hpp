#pragma once
// What a closed-loop run recorded, one row per simulation step.
#include <vector>

#include "parkstack/core/pose.hpp"

namespace parkstack::core {

struct TraceRow {
  double t = 0.0;          // s
  Pose pose;
  double speed = 0.0;      // m/s, signed (negative in reverse)
  double steer = 0.0;      // rad, front-wheel angle
  int gear = 1;            // +1 forward, -1 reverse
  double clearance = 0.0;  // m, to the nearest obstacle
  bool contact = false;
  double steer_cmd = 0.0;      // rad, the wheel angle commanded this step
  double cross_track = 0.0;    // m, of the true pose to the path being tracked
  double heading_error = 0.0;  // rad, of the true pose against that path
  int replans = 0;             // paths replanned so far
};

struct Trace {
  std::vector<TraceRow> rows;
};

}  // namespace parkstack::core
