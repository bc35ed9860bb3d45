# Benchmarks (Google Benchmark): build/bin/hybridcal-bench-*. Never run as timed unit tests.
if(benchmark_FOUND)
  add_executable(hybridcal-bench-storage bench_storage.cpp)
  target_link_libraries(hybridcal-bench-storage PRIVATE hybridcal_storage benchmark::benchmark hybridcal_options)
  target_compile_definitions(hybridcal-bench-storage PRIVATE HYBRIDCAL_TEST_DATA="${HYBRIDCAL_TEST_DATA}")
else()
  message(STATUS "Google Benchmark not found: no benchmarks (Debian package libbenchmark-dev)")
endif()
