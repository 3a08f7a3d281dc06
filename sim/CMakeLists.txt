find_package(box2d REQUIRED)

parkstack_module(sim
  SOURCES src/agents.cpp src/car_model.cpp src/sensors.cpp src/agent_world.cpp src/world.cpp src/closed_loop.cpp src/manoeuvre.cpp
  PUBLIC_DEPS parkstack::core parkstack::controller
  PRIVATE_DEPS box2d::box2d)
