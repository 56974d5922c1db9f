// The unit tests' main: ctest -j runs one test per core, so each test runs on
// one thread unless OMP_NUM_THREADS says otherwise (the tests about threads
// set their own counts), with the applications' short spin at OpenMP
// barriers. Two-thread tests side by side on two cores ran 7x slower than
// one thread each (StillWater.VelocityVerletKeepsUndampedWaterStill: 92 s
// against 13-17 s) and one timed out in CI.

#include "core/Application.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdlib>

int main(int argc, char** argv) {
    msph::Application::tuneOpenMP(argv);
    if (!std::getenv("OMP_NUM_THREADS")) omp_set_num_threads(1);
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
