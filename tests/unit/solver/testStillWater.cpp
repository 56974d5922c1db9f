// Still water held by dynamic boundary particles: the pressure at the bottom
// of a column 40 dx deep is hydrostatic. Over the last 0.5 s of 2 s, the mean
// pressure of the fluid particles in the bottom tenth of the column is within
// 3% of rho0 g d at their mean depth d below the current free surface (the
// highest fluid particle plus dx/2). Standard WCSPH as in the dam break.
// Over the same window, a probe on the floor reads rho0 g d at the depth of
// its sampling point (h above the floor) within 2%, a probe at mid-depth
// within 2%, and a gauge (highest wet point, and integral) reads the still-water depth within dx/2; with adami
// walls, their pressure brought to the floor face (pWall) reads rho0 g d
// within 2%.
#include "../core/TestFiles.hpp"
#include "SolverCase.hpp"
#include "SphSolver.hpp"
#include "core/Libraries.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace msph;

namespace {

const char* header = "FoamFile { version 2.0; format ascii; class dictionary; }\n";

const std::string artificial = "model artificial;\nartificialCoeffs { alpha 0.08; }\n";

void writeStillWaterCase(const test::TempDir& dir, double endTime, const std::string& boundaryType, int layers,
                         const std::string& extraSchemes = "", const std::string& turbulence = artificial) {
    dir.write("system/controlDict", std::string(header) +
                                        "libs (msphKernels msphTurbulence msphCorrections msphBoundaries msphSampling);\n"
                                        "endTime " + std::to_string(endTime) + ";\nwriteInterval 0.5;\nlogInterval 100000;\n");
    // 20 dx wide, 40 dx deep, dx = 1 cm, in a tank 60 dx high
    dir.write("system/blockParticlesDict", std::string(header) +
                                               "dimension 2;\ndx 0.01;\n"
                                               "fluid { water { type box; min (0 0); max (0.2 0.4); } }\n"
                                               "walls { tank { type box; min (0 0); max (0.2 0.6); layers " + std::to_string(layers) +
                                               "; open (yMax); } }\n");
    dir.write("system/msphSchemes", std::string(header) + "kernel cubicSpline;\nsmoothingLength { hdx 1.25; }\n"
                                                          "xsph { epsilon 0.5; }\nCFL 0.3;\nboundary { type " + boundaryType + "; }\n" +
                                                          extraSchemes);
    dir.write("constant/physicalProperties", std::string(header) +
                                                 "rho0 1000;\ng (0 -9.81);\n"
                                                 "equationOfState { type tait; c0 20; }\n");  // 10 sqrt(g d)
    dir.write("constant/turbulenceProperties", std::string(header) + turbulence);
    dir.write("system/probesDict", std::string(header) +
                                       "pressure { type probes; fields (p pWall); probeLocations ((0.1 0) (0.1 0.2)); }\n"
                                       "level { type gauges; gaugeLocations ((0.1 0)); }\n"
                                       "wire { type gauges; method integral; gaugeLocations ((0.1 0)); }\n");
}

// Mean of each column of a probe file over rows with time >= from.
std::vector<double> meanColumns(const std::string& path, double from) {
    std::ifstream in(path);
    std::string line;
    std::vector<double> sum;
    long rows = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        double t, v;
        ss >> t;
        if (t < from) continue;
        for (std::size_t i = 0; ss >> v; ++i) {
            if (sum.size() <= i) sum.push_back(0);
            sum[i] += v;
        }
        ++rows;
    }
    for (double& s : sum) s /= std::max(rows, 1L);
    return sum;
}

}  // namespace

namespace {

void stillWater(const std::string& boundaryType, int layers) {
    test::TempDir dir;
    const double endTime = 2.0, window = 0.5;
    writeStillWaterCase(dir, endTime, boundaryType, layers);
    const std::string cmd = std::string(MSPH_BIN_DIR) + "/blockParticles -case " + dir.path() + " > " + dir.path("log.blockParticles");
    ASSERT_EQ(std::system(cmd.c_str()), 0);

    const Dictionary controlDict = Dictionary::read(dir.path("system/controlDict"));
    loadLibraries(controlDict);
    SphSolver<2> solver(dir.path(), controlDict);

    const double rho0 = 1000, g = 9.81, dx = 0.01;
    double sumP = 0, sumHydro = 0, sumSurface = 0;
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
        sumSurface += surface;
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

    const double surface = sumSurface / samples, h = 1.25 * dx;
    const auto probe = meanColumns(dir.path("postProcessing/pressure/0/p"), endTime - window);
    const auto level = meanColumns(dir.path("postProcessing/level/0/height"), endTime - window);
    ASSERT_EQ(probe.size(), 2u);
    ASSERT_EQ(level.size(), 1u);
    std::printf("still water: floor probe %.1f Pa vs rho0 g (d - h) %.1f Pa (ratio %.4f); mid-depth probe %.1f Pa vs %.1f "
                "Pa (ratio %.4f); gauge %.5f m, surface %.5f m\n",
                probe[0], rho0 * g * (surface - h), probe[0] / (rho0 * g * (surface - h)), probe[1],
                rho0 * g * (surface - 0.2), probe[1] / (rho0 * g * (surface - 0.2)), level[0], surface);
    EXPECT_NEAR(probe[0] / (rho0 * g * (surface - h)), 1.0, 0.02);
    EXPECT_NEAR(probe[1] / (rho0 * g * (surface - 0.2)), 1.0, 0.02);
    EXPECT_NEAR(level[0], surface, 0.5 * dx);
    // The integral gauge: the fluid's volume per unit length of the line, the depth for a foot on the floor.
    const auto wire = meanColumns(dir.path("postProcessing/wire/0/height"), endTime - window);
    ASSERT_EQ(wire.size(), 1u);
    std::printf("still water: integral gauge %.5f m, surface %.5f m\n", wire[0], surface);
    EXPECT_NEAR(wire[0], surface, 0.5 * dx);
    // The wall model's pressure brought to the floor face: rho0 g d there.
    const auto wall = meanColumns(dir.path("postProcessing/pressure/0/pWall"), endTime - window);
    std::printf("still water (%s): pWall on the floor %.1f Pa vs rho0 g d %.1f Pa (ratio %.4f)\n", boundaryType.c_str(),
                wall[0], rho0 * g * surface, wall[0] / (rho0 * g * surface));
    if (boundaryType == "adami") EXPECT_NEAR(wall[0] / (rho0 * g * surface), 1.0, 0.02);
    EXPECT_NEAR(level[0], 0.4, 0.5 * dx);

    // The column neither leaks nor lost particles, and stays near rest.
    const auto& P = solver.particles();
    double maxSpeed = 0, lowest = 1e9;
    for (std::size_t a = 0; a < P.size(); ++a)
        if (P.type[a] == fluid) {
            maxSpeed = std::max(maxSpeed, P.u[a].norm());
            lowest = std::min(lowest, P.x[a][1]);
            EXPECT_GT(P.x[a][1], 0.0);
            EXPECT_GT(P.x[a][0], 0.0);
            EXPECT_LT(P.x[a][0], 0.2);
        }
    EXPECT_LT(maxSpeed, 0.05 * std::sqrt(g * 0.4)) << "still water stays still";
    // The gap between the floor face (y = 0) and the fluid: dx/2 at the start.
    std::printf("still water (%s): lowest fluid particle %.2f dx above the floor face\n", boundaryType.c_str(), lowest / dx);
    if (boundaryType == "adami") EXPECT_LT(lowest, dx) << "no gap between fluid and wall wider than dx/2";
}

}  // namespace

TEST(StillWater, BottomPressureIsHydrostatic) { stillWater("dynamic", 2); }

// Walls whose pressure follows the fluid (Adami et al. 2012), with the three
// layers their extrapolation needs to fill the kernel support.
TEST(StillWater, AdamiWallsHoldItWithoutGap) { stillWater("adami", 3); }

namespace {

// The top fluid speed after endTime of still water with laminar + SPS
// viscosity (nearly inviscid at rest) and the given time scheme.
double topSpeedWithLaminarSPS(const std::string& scheme, const std::string& boundary = "dynamic", int layers = 2,
                              const std::string& extraSchemes = "", double endTime = 2.0) {
    test::TempDir dir;
    writeStillWaterCase(dir, endTime, boundary, layers, "timeScheme " + scheme + ";\n" + extraSchemes,
                        "model laminarSPS;\nlaminarSPSCoeffs { nu 1e-6; Cs 0.12; CI 0.00066; }\n");
    const Dictionary controlDict = test::prepareCase(dir);
    SphSolver<2> solver(dir.path(), controlDict);
    solver.run();
    double top = 0;
    for (std::size_t a = 0; a < solver.particles().size(); ++a)
        if (solver.particles().type[a] == fluid) top = std::max(top, solver.particles().u[a].norm());
    return top;
}

}  // namespace

// The predictor-corrector at CFL 0.3 amplifies undamped sound (by
// sqrt(1 + (omega dt)^4/4) per step); laminar + SPS do not damp it, artificial
// viscosity would. Velocity Verlet is neutral: the column stays at rest.
TEST(StillWater, VelocityVerletKeepsUndampedWaterStill) {
    const double scale = std::sqrt(9.81 * 0.4);
    const double verlet = topSpeedWithLaminarSPS("velocityVerlet"), midpoint = topSpeedWithLaminarSPS("predictorCorrector");
    std::printf("still water, laminarSPS, 2 s: top speed %.4f sqrt(g d) with velocityVerlet, %.4f with predictorCorrector\n",
                verlet / scale, midpoint / scale);
    EXPECT_LT(verlet, 0.01 * scale);
    EXPECT_GT(midpoint, 5 * verlet);
}

// mSPH-T-K (completeness-corrected kernel and gradient, XSPH with W^m,
// corrected density re-initialisation, laminar + SPS) on adami walls with
// velocity Verlet. With the corrected gradient sum_b V_b G_ab = 0, so in the
// paper's and Bonet & Lok's forms a particle's own pressure exerts no force
// and any arrangement of particles balances a linear pressure: the column
// disorders and moves (0.12 sqrt(g d) within 1 s). momentumGradient
// stabilised, the mean of the conservative form and standard SPH's, restores
// the force that holds particles apart: the column stays still (the issue's
// target, top speed below 1% of sqrt(g d); measured 0.8%, standard SPH-T's
// pressure force 0.7%).
TEST(StillWater, StabilisedMomentumKeepsCorrectedMethodStill) {
    const double scale = std::sqrt(9.81 * 0.4);
    const std::string mSPHTK = "kernelCorrection completeness;\ncompletenessCoeffs { minReciprocalCondition 0.1; }\n"
                               "densityFilter { type reinitialise; kernel completeness; interval 20; }\n";
    const double stabilised =
        topSpeedWithLaminarSPS("velocityVerlet", "adami", 3, mSPHTK + "momentumGradient stabilised;\n", 1.0);
    const double conservative =
        topSpeedWithLaminarSPS("velocityVerlet", "adami", 3, mSPHTK + "momentumGradient conservative;\n", 1.0);
    std::printf("still water, mSPH-T-K, velocityVerlet, 1 s: top speed %.4f sqrt(g d) stabilised, %.4f conservative\n",
                stabilised / scale, conservative / scale);
    EXPECT_LT(stabilised, 0.01 * scale);
    EXPECT_GT(conservative, 5 * stabilised);
}
