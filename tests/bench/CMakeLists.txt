# Benchmarks: built with the project, run by hand or by tests/bench/Allbench,
# never as tests.
find_package(benchmark REQUIRED)
add_executable(benchInteractionPass benchInteractionPass.cpp)
target_link_libraries(benchInteractionPass PRIVATE msphInteraction benchmark::benchmark)
set_target_properties(benchInteractionPass PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
