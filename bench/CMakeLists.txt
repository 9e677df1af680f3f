# bench/: benchmark programs (not timed tests), plot scripts and recorded results.

# bench/validator_scaling.cpp: the shared validator and the map JSON on large maps (issue 2).
add_executable(validator-scaling validator_scaling.cpp)
target_link_libraries(validator-scaling PRIVATE termes_io termes_generators termes_compilers CLI11::CLI11 termes_warnings)

# bench/sim: the Sec. 8 experiment (transition probabilities and the construction simulator).
add_executable(simulation-experiment sim/simulation_experiment.cpp)
target_link_libraries(simulation-experiment PRIVATE termes_libraries CLI11::CLI11 termes_warnings)

# bench/bfd_scaling.cpp: the BFD compilers on flat squares against the targets (docs/results.md).
add_executable(bfd-scaling bfd_scaling.cpp)
target_link_libraries(bfd-scaling PRIVATE termes_libraries CLI11::CLI11 termes_warnings)

# termes-bench itself (its scaling library included) is in apps/termes-bench/; the fig4 plot
# script and the recorded results live in bench/fig4 and bench/results/.

# bench/completeness_study.cpp: how often BFD fails on buildable structures (issue 6).
add_executable(completeness-study completeness_study.cpp)
target_link_libraries(completeness-study PRIVATE termes_libraries CLI11::CLI11 termes_warnings)

# bench/exact_performance.cpp: the exact compiler's targets (issue 6).
add_executable(exact-performance exact_performance.cpp)
target_link_libraries(exact-performance PRIVATE termes_libraries CLI11::CLI11 termes_warnings)

# bench/quality: the construction-quality measures against the simulator (docs/results.md).
add_executable(quality-vs-simulation quality/quality_vs_simulation.cpp)
target_link_libraries(quality-vs-simulation PRIVATE termes_libraries CLI11::CLI11 termes_warnings)

# bench/repair: termes repair on unbuildable random and terrain structures (docs/results.md).
add_executable(repair-bench repair/repair_bench.cpp)
target_link_libraries(repair-bench PRIVATE termes_libraries CLI11::CLI11 termes_warnings)
