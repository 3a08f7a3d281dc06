parkstack_module(controller
  SOURCES src/pure_pursuit.cpp src/speed_profile.cpp src/pose_filter.cpp src/delay_compensator.cpp src/replanning.cpp src/tracker.cpp src/tracker_sensing.cpp src/perception.cpp src/safety.cpp
  PUBLIC_DEPS parkstack::core)
