parkstack_module(core
  SOURCES src/agents.cpp src/range_sensors.cpp src/geometry.cpp src/box_grid.cpp src/collision.cpp src/contact.cpp src/number_text.cpp src/closest_name.cpp src/path.cpp src/random.cpp src/triangulate.cpp
  PUBLIC_DEPS Eigen3::Eigen)
