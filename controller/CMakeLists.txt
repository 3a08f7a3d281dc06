parkstack_module(controller
  SOURCES src/pure_pursuit.cpp
  PUBLIC_DEPS parkstack::core)
