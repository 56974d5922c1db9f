// settleParticles (SphSolver::settle): dynamic relaxation of a start state at rest. Still water
// 0.24 m deep (dx = 0.01 m) in a 2D adami tank, mSPH-T-K with the wall tutorials' settings
// (laminar + SPS, the correction, stabilised force, re-initialisation, velocity Verlet): started
// from the lattice with the hydrostatic density, which is not the discrete equilibrium at the
// walls and the free surface, the water rings with the tank's acoustic modes, its top speed
// over the first 0.3 s 1.28% of sqrt(g d) (measured; interior noise 1.4% of rho0 g d). Settled
// first for 40 d / c0 of pseudo-time under kinetic damping, the same run reaches 0.41% (noise
// 0.32%), and for 8 / omega_1 under viscous damping at 2 omega_1 (settleParticles' default)
// 0.47%: the test requires below 0.6% and under half the unsettled run's for each. (Over 0.3 s
// the two are alike; the sloshing mode that kinetic damping leaves shows over seconds, in the 3D
// tank of doc/stability.md.) The settled state is
// written over the start directory, at rest, with no particle moved as far as dx. Fluid that
// flows (a dam-break column without its gate) is refused and nothing is written. The settled
// state is the same to the last bit on 1 and 2 threads.
#include "../core/TestFiles.hpp"
#include "SolverCase.hpp"
#include "SphSolver.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

using namespace msph;

namespace {

const char* header = "FoamFile { version 2.0; format ascii; class dictionary; }\n";

void writeTank(const test::TempDir& dir, const std::string& fluidMax) {
    dir.write("system/controlDict", std::string(header) +
                                        "libs (msphKernels msphTurbulence msphCorrections msphBoundaries);\n"
                                        "endTime 0.3;\nwriteInterval 1;\nlogInterval 100000;\nwriteFormat binary;\n");
    dir.write("system/blockParticlesDict", std::string(header) + "dimension 2;\ndx 0.01;\n"
                                                                 "fluid { water { type box; min (0 0); max (" + fluidMax + "); } }\n"
                                                                 "walls { tank { type box; min (0 0); max (0.24 0.3); layers 3; open (yMax); } }\n");
    dir.write("system/msphSchemes",
              std::string(header) +
                  "kernel cubicSpline;\nsmoothingLength { hdx 1.25; }\nxsph { epsilon 0.5; }\nCFL 0.3;\n"
                  "timeScheme velocityVerlet;\nkernelCorrection completeness;\nmomentumGradient stabilised;\n"
                  "completenessCoeffs { minReciprocalCondition 0.1; }\n"
                  "densityFilter { type reinitialise; kernel completeness; interval 20; }\n"
                  "densityDiffusion { type fourtakas; delta 0.1; }\n"
                  "boundary { type adami; wallViscosity freeSlip; pressureFloor hydrostatic; }\n");
    dir.write("constant/physicalProperties", std::string(header) + "rho0 1000;\ng (0 -9.81);\n"
                                                                   "equationOfState { type tait; c0 15.34; }\n");  // 10 sqrt(g d)
    dir.write("constant/turbulenceProperties",
              std::string(header) + "model laminarSPS;\nlaminarSPSCoeffs { nu 1e-6; Cs 0.12; CI 0.00066; }\n");
}

std::string contents(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

enum class Settling { none, kinetic, viscous };

//- The top fluid speed over the 0.3 s run, settled first or not.
double topSpeed(Settling settle) {
    test::TempDir dir;
    writeTank(dir, "0.24 0.24");
    const Dictionary controlDict = test::prepareCase(dir);
    if (settle != Settling::none) {
        SphSolver<2> settler(dir.path(), controlDict);
        const double omega = settler.firstSloshingFrequency();
        const auto r = settle == Settling::kinetic ? settler.settle(40 * 0.25 / 15.34, 0.01)
                                                   : settler.settle(8 / omega, 0.01, 2 * omega);
        if (settle == Settling::kinetic) {
            EXPECT_GT(r.resets, 0);
            EXPECT_LT(r.lastPeak, 0.01 * r.firstPeak);  // the kinetic energy at rest is gone
        } else {
            EXPECT_EQ(r.resets, 0);
        }
        EXPECT_LT(r.largestMove, 0.01);
        EXPECT_GT(r.largestMove, 0);
        TimeState state;
        const ParticleSet<2> P = readTimeDirectory<2>(dir.path(), "0", state);
        EXPECT_EQ(state.time, 0);
        EXPECT_EQ(state.step, 0);
        for (std::size_t a = 0; a < P.size(); ++a) EXPECT_EQ(P.u[a].norm(), 0);  // written at rest
    }
    SphSolver<2> solver(dir.path(), controlDict);
    return test::runTopFluidSpeed(solver);
}

}  // namespace

TEST(Settle, SettledStillWaterStartsStill) {
    const double scale = std::sqrt(9.81 * 0.24);
    const double raw = topSpeed(Settling::none), settled = topSpeed(Settling::kinetic), viscous = topSpeed(Settling::viscous);
    std::printf("still water 2D, mSPH-T-K, first 0.3 s: top speed %.4f sqrt(g d) from the lattice, %.4f settled "
                "(kinetic damping), %.4f (viscous damping)\n", raw / scale, settled / scale, viscous / scale);
    EXPECT_LT(settled, 0.006 * scale);
    EXPECT_LT(settled, 0.5 * raw);
    EXPECT_LT(viscous, 0.006 * scale);
    EXPECT_LT(viscous, 0.5 * raw);
}

TEST(Settle, FirstSloshingFrequencyIsTheBasinsOfTheFluidsSize) {
    // the 0.24 x 0.24 m water of the tank: particle centres 0.23 m apart along each axis, + dx
    test::TempDir dir;
    writeTank(dir, "0.24 0.24");
    const Dictionary controlDict = test::prepareCase(dir);
    SphSolver<2> solver(dir.path(), controlDict);
    const double k = std::numbers::pi / 0.24;
    EXPECT_NEAR(solver.firstSloshingFrequency(), std::sqrt(9.81 * k * std::tanh(k * 0.24)), 1e-9);
}

TEST(Settle, RefusesFluidThatFlows) {
    test::TempDir dir;
    writeTank(dir, "0.06 0.2");  // a column against the left wall: it collapses
    const Dictionary controlDict = test::prepareCase(dir);
    const std::string before = contents(dir.path("0/particles/positions"));
    SphSolver<2> solver(dir.path(), controlDict);
    const std::string error = test::errorOf([&] { solver.settle(1.0, 0.01); });
    EXPECT_NE(error.find("flows rather than settles"), std::string::npos) << error;
    EXPECT_NE(error.find("Nothing was written"), std::string::npos) << error;
    EXPECT_EQ(contents(dir.path("0/particles/positions")), before);
}

TEST(Settle, IsBitwiseTheSameFor1And2Threads) {
    std::string written[2];
    const int before = omp_get_max_threads();
    for (int threads = 1; threads <= 2; ++threads) {
        omp_set_num_threads(threads);
        test::TempDir dir;
        writeTank(dir, "0.24 0.24");
        const Dictionary controlDict = test::prepareCase(dir);
        SphSolver<2> solver(dir.path(), controlDict);
        EXPECT_GT(solver.settle(0.1, 0.01).resets, 0);
        written[threads - 1] = contents(dir.path("0/particles/positions")) + contents(dir.path("0/particles/rho"));
    }
    omp_set_num_threads(before);
    EXPECT_EQ(written[0], written[1]);
}
