# SPDX-License-Identifier: Apache-2.0
# Benchmarks (Google Benchmark): speed is measured here, never asserted in unit tests.
# Figures and the commands that produce them: docs/performance.md.
find_package(benchmark REQUIRED)
add_executable(bench_method bench_method.cpp)
target_link_libraries(bench_method PRIVATE snapid_method snapid_cell snapid_test_support benchmark::benchmark)

add_executable(bench_cell bench_cell.cpp)
target_link_libraries(bench_cell PRIVATE snapid_cell benchmark::benchmark)
