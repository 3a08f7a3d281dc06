find_package(box2d REQUIRED)

parkstack_module(sim
  SOURCES src/car_model.cpp src/world.cpp src/closed_loop.cpp src/manoeuvre.cpp
  PUBLIC_DEPS parkstack::core parkstack::controller
  PRIVATE_DEPS box2d::box2d)
