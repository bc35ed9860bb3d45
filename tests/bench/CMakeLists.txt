# Benchmarks (Google Benchmark): build/bin/hybridcal-bench*. Figures quoted in README; never run
# as timed unit tests.
# The task plan's study (issue 14): the criterion's sources and its certified bound (no benchmark).
add_executable(hybridcal-study-taskplan study_taskplan.cpp)
target_link_libraries(hybridcal-study-taskplan PRIVATE hybridcal_solver hybridcal_options)

if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: no benchmarks (Debian package libbenchmark-dev)")
  return()
endif()

add_executable(hybridcal-bench bench_kinematics.cpp)
target_link_libraries(hybridcal-bench PRIVATE hybridcal_solver hybridcal_storage benchmark::benchmark hybridcal_options)
target_compile_definitions(hybridcal-bench PRIVATE HYBRIDCAL_TEST_DATA="${HYBRIDCAL_TEST_DATA}")

add_executable(hybridcal-bench-storage bench_storage.cpp)
target_link_libraries(hybridcal-bench-storage PRIVATE hybridcal_storage benchmark::benchmark hybridcal_options)
target_compile_definitions(hybridcal-bench-storage PRIVATE HYBRIDCAL_TEST_DATA="${HYBRIDCAL_TEST_DATA}")

# The documented worst case of the trace import (issue 13): 200 000 simulated samples.
add_executable(hybridcal-bench-trace bench_trace.cpp)
target_link_libraries(hybridcal-bench-trace PRIVATE hybridcal_core benchmark::benchmark hybridcal_options)

# compensate (issue 10): a 1 000 000-point CSV tool path to an axis program at 1 µm.
add_executable(hybridcal-bench-toolpath bench_toolpath.cpp)
target_link_libraries(hybridcal-bench-toolpath PRIVATE hybridcal_solver hybridcal_storage benchmark::benchmark hybridcal_options)

# Measurement programs (issue 9): a 200-pose program and the accuracy prediction.
add_executable(hybridcal-bench-program bench_program.cpp)
target_link_libraries(hybridcal-bench-program PRIVATE hybridcal_solver benchmark::benchmark hybridcal_options)

# Assembly of a one-hour run at 1 kHz (issue 9): 3.6 M machine rows + the ball-bar log.
add_executable(hybridcal-bench-assembly bench_assembly.cpp)
target_link_libraries(hybridcal-bench-assembly PRIVATE hybridcal_core benchmark::benchmark hybridcal_options)
target_compile_definitions(hybridcal-bench-assembly PRIVATE HYBRIDCAL_TEST_DATA="${HYBRIDCAL_TEST_DATA}")
target_include_directories(hybridcal-bench-assembly PRIVATE ${CMAKE_SOURCE_DIR})

# Choosing a task plan from 2 000 candidates (issue 14).
add_executable(hybridcal-bench-taskplan bench_taskplan.cpp)
target_link_libraries(hybridcal-bench-taskplan PRIVATE hybridcal_solver benchmark::benchmark hybridcal_options)
