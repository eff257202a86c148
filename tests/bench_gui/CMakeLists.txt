# GUI under load: the real app path (MainWindow + FusionWorker on its QThread, connected to the
# simulated device at 2 kHz). The smoke test (label bench) runs it for a few seconds under Xvfb;
# the real measurement is
# `tests/run-gui-test.sh build/dev/tests/bench_gui/sins_gui_load_bench --minutes 10`.
add_executable(sins_gui_load_bench gui_load_bench.cpp frame_profile.cpp)
sins_target_options(sins_gui_load_bench)
target_include_directories(sins_gui_load_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sins_gui_load_bench PRIVATE sins_ui sins_io sins_core)
add_test(NAME bench.gui_load_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/../run-gui-test.sh $<TARGET_FILE:sins_gui_load_bench>
          --minutes 0.1 --profile)
set_tests_properties(bench.gui_load_smoke PROPERTIES LABELS "bench;gui" TIMEOUT 300)
