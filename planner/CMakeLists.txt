find_package(ompl REQUIRED)  # no imported target in OMPL 1.5.2 (docs/architecture.md)
find_package(Threads REQUIRED)  # the quality mode's searches run beside its sampling

parkstack_module(planner
  SOURCES src/reeds_shepp.cpp src/rs_words.cpp src/y_index.cpp src/motion.cpp src/optimize.cpp src/arrt.cpp
          src/ompl_baselines.cpp src/options.cpp src/planner_settings.cpp src/result.cpp src/plan.cpp src/forward_approach.cpp
          src/obstacle_distance_grid.cpp src/hybrid_astar.cpp src/portfolio.cpp src/hybrid_refine.cpp
          src/polish.cpp src/hybrid_stage.cpp src/dubins.cpp src/huge_page_pool.cpp
  PUBLIC_DEPS parkstack::core)
target_include_directories(parkstack_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(parkstack_planner PRIVATE ${OMPL_LIBRARIES} Threads::Threads)
