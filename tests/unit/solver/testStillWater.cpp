// Still water held by dynamic boundary particles: the pressure at the bottom
// of a column 40 dx deep is hydrostatic. Over the last 0.5 s of 2 s, the mean
// pressure of the fluid particles in the bottom tenth of the column is within
// 3% of rho0 g d at their mean depth d below the current free surface (the
// highest fluid particle plus dx/2). Standard WCSPH as in the dam break.
#include "../core/TestFiles.hpp"
#include "SphSolver.hpp"
#include "core/Libraries.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace msph;

namespace {

const char* header = "FoamFile { version 2.0; format ascii; class dictionary; }\n";

void writeStillWaterCase(const test::TempDir& dir, double endTime) {
    dir.write("system/controlDict", std::string(header) +
                                        "libs (msphKernels msphTurbulence msphBoundaries);\n"
                                        "endTime " + std::to_string(endTime) + ";\nwriteInterval 0.5;\nlogInterval 100000;\n");
    // 20 dx wide, 40 dx deep, dx = 1 cm, in a tank 60 dx high
    dir.write("system/blockParticlesDict", std::string(header) +
                                               "dimension 2;\ndx 0.01;\n"
                                               "fluid { water { type box; min (0 0); max (0.2 0.4); } }\n"
                                               "walls { tank { type box; min (0 0); max (0.2 0.6); layers 2; open (yMax); } }\n");
    dir.write("system/msphSchemes", std::string(header) + "kernel cubicSpline;\nsmoothingLength { hdx 1.25; }\n"
                                                          "xsph { epsilon 0.5; }\nCFL 0.3;\nboundary { type dynamic; }\n");
    dir.write("constant/physicalProperties", std::string(header) +
                                                 "rho0 1000;\ng (0 -9.81);\n"
                                                 "equationOfState { type tait; c0 20; }\n");  // 10 sqrt(g d)
    dir.write("constant/turbulenceProperties", std::string(header) + "model artificial;\nartificialCoeffs { alpha 0.08; }\n");
}

}  // namespace

TEST(StillWater, BottomPressureIsHydrostatic) {
    test::TempDir dir;
    const double endTime = 2.0, window = 0.5;
    writeStillWaterCase(dir, endTime);
    const std::string cmd = std::string(MSPH_BIN_DIR) + "/blockParticles -case " + dir.path() + " > " + dir.path("log.blockParticles");
    ASSERT_EQ(std::system(cmd.c_str()), 0);

    const Dictionary controlDict = Dictionary::read(dir.path("system/controlDict"));
    loadLibraries(controlDict);
    SphSolver<2> solver(dir.path(), controlDict);

    const double rho0 = 1000, g = 9.81, dx = 0.01;
    double sumP = 0, sumHydro = 0;
    long samples = 0;
    solver.onStep = [&](const SolverView<2>& v) {
        if (v.time < endTime - window) return;
        const auto& P = v.particles;
        double top = -1e9;
        for (std::size_t a = 0; a < P.size(); ++a)
            if (P.type[a] == fluid) top = std::max(top, P.x[a][1]);
        const double surface = top + 0.5 * dx, tenth = 0.1 * surface;
        double p = 0, depth = 0;
        int n = 0;
        for (std::size_t a = 0; a < P.size(); ++a)
            if (P.type[a] == fluid && P.x[a][1] < tenth) {
                p += v.p[a];
                depth += surface - P.x[a][1];
                ++n;
            }
        ASSERT_GT(n, 0);
        sumP += p / n;
        sumHydro += rho0 * g * depth / n;
        ++samples;
    };
    solver.run();
    ASSERT_GT(samples, 100);
    const double meanP = sumP / samples, meanHydro = sumHydro / samples;
    std::printf("still water: mean bottom-tenth pressure %.1f Pa, rho0 g d %.1f Pa, ratio %.4f (%ld samples)\n", meanP,
                meanHydro, meanP / meanHydro, samples);
    EXPECT_NEAR(meanP / meanHydro, 1.0, 0.03);

    // The column neither leaks nor lost particles, and stays near rest.
    const auto& P = solver.particles();
    double maxSpeed = 0;
    for (std::size_t a = 0; a < P.size(); ++a)
        if (P.type[a] == fluid) {
            maxSpeed = std::max(maxSpeed, P.u[a].norm());
            EXPECT_GT(P.x[a][1], 0.0);
            EXPECT_GT(P.x[a][0], 0.0);
            EXPECT_LT(P.x[a][0], 0.2);
        }
    EXPECT_LT(maxSpeed, 0.05 * std::sqrt(g * 0.4)) << "still water stays still";
}
