# Experiments at scale: the matrix of scenarios x configurations x seeds, the
# streaming results file with resume, worker processes, shards, merge, and
# the summaries (text, CSV, JSON, JUnit, OMPL's benchmark log).
parkstack_module(runner
  SOURCES src/experiment.cpp src/matrix.cpp src/results.cpp src/pool.cpp src/summary.cpp src/progress.cpp src/resume.cpp
  PUBLIC_DEPS parkstack::stack
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
