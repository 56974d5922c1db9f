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
# Not a benchmark, but about the optimised code only: no pair loop calls an
# out-of-line Eigen function (pairLoopsInlined.sh says why).
add_test(NAME build.pairLoopsInlined COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pairLoopsInlined.sh $<TARGET_FILE:msphInteraction>)
set_tests_properties(build.pairLoopsInlined PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
