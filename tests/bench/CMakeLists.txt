# Benchmarks: built with the project, run by hand or by tests/bench/Allbench,
# never as tests.
find_package(benchmark REQUIRED)
add_executable(benchInteractionPass benchInteractionPass.cpp)
target_link_libraries(benchInteractionPass PRIVATE msphInteraction benchmark::benchmark)
set_target_properties(benchInteractionPass PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# One whole step of the solver loop on a dam break (sets its case up with blockParticles).
add_executable(benchStep benchStep.cpp)
target_link_libraries(benchStep PRIVATE msphFoamSolver benchmark::benchmark)
target_compile_definitions(benchStep PRIVATE MSPH_BIN_DIR="${MSPH_PLATFORM_DIR}/bin" MSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(benchStep blockParticles msphKernels msphCorrections msphBoundaries msphSampling)
set_target_properties(benchStep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
