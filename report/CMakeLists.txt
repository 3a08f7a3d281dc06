# The pictures and reports of runs and experiments, above stack, runner and render: the scene layers of
# a run, its video and HTML report with the trace plots (`parkstack run --report`,
# Python's parkstack.report()).
parkstack_module(report
  SOURCES src/run_pictures.cpp src/run_report.cpp src/experiment_report.cpp src/scripts.cpp
  PUBLIC_DEPS parkstack::stack parkstack::runner parkstack::render
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(parkstack_report PRIVATE
  PARKSTACK_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/bench/report.py"
  PARKSTACK_TRACE_PLOTS_SCRIPT="${PROJECT_SOURCE_DIR}/render/plots/trace_plots.py"
  PARKSTACK_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}/parkstack")
