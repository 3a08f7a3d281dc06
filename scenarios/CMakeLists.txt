parkstack_module(scenarios
  SOURCES src/agents_format.cpp src/load.cpp src/json_format.cpp src/json_reader.cpp src/tpcap.cpp src/validate.cpp src/generate.cpp src/car_park.cpp
  PUBLIC_DEPS parkstack::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
