// A free rotating square patch (no gravity, no walls) for 1 s: the drift of
// its angular momentum L = sum m (x u_y - y u_x), for SPH-T, mSPH-T-K with the
// paper's consistent pressure force and with Bonet & Lok's conservative one
// (the paper's central claim for the correction is accuracy; this reports what
// each form does to a conserved quantity).
#include "../core/TestFiles.hpp"
#include "SphSolver.hpp"
#include "core/Libraries.hpp"
#include "particles/ParticleGenerators.hpp"

#include <gtest/gtest.h>

using namespace msph;

namespace {

const char* header = "FoamFile { version 2.0; format ascii; class dictionary; }\n";

struct Drift {
    bool finished;
    double endTime, relativeDrift;
    std::string error;
};

Drift rotatingPatch(const std::string& schemes) {
    test::TempDir dir;
    const double dx = 0.05, omega = 1.0;  // a 1 m square, 20 x 20 particles
    dir.write("system/controlDict", std::string(header) +
                                        "libs (msphKernels msphCorrections msphTurbulence msphBoundaries);\n"
                                        "endTime 1;\nwriteInterval 1;\nlogInterval 100000;\n");
    dir.write("system/blockParticlesDict", std::string(header) + "dimension 2;\ndx 0.05;\n");
    dir.write("system/msphSchemes", std::string(header) + "kernel cubicSpline;\nboundary { type dynamic; }\n" + schemes);
    dir.write("constant/physicalProperties", std::string(header) + "rho0 1000;\ng (0 0);\n"
                                                                   "equationOfState { type tait; c0 7; }\n");  // 10 u_max
    dir.write("constant/turbulenceProperties", std::string(header) + "model laminarSPS;\n");
    ParticleSet<2> P;
    for (const auto& x : fillBox<2>(Vector<2>(-0.5, -0.5), Vector<2>(0.5, 0.5), dx))
        P.add(x, Vector<2>(-omega * x[1], omega * x[0]), 1000, 1000 * dx * dx, fluid);
    writeTimeDirectory<2>(dir.path(), "0", P, {}, TimeState{}, false, 17);

    auto L = [](const ParticleSet<2>& Q) {
        double l = 0;
        for (std::size_t a = 0; a < Q.size(); ++a) l += Q.m[a] * (Q.x[a][0] * Q.u[a][1] - Q.x[a][1] * Q.u[a][0]);
        return l;
    };
    const double L0 = L(P);
    const Dictionary controlDict = Dictionary::read(dir.path("system/controlDict"));
    loadLibraries(controlDict);
    SphSolver<2> solver(dir.path(), controlDict);
    try {
        solver.run();
    } catch (const FatalError& e) {
        return {false, solver.time(), 0, test::firstLine(e.what())};
    }
    return {true, solver.time(), (L(solver.particles()) - L0) / L0, ""};
}

}  // namespace

TEST(RotatingPatch, AngularMomentumDrift) {
    const Drift sphT = rotatingPatch("kernelCorrection none;\n");
    const Drift consistent = rotatingPatch("kernelCorrection completeness;\nmomentumGradient consistent;\n"
                                           "densityFilter { type reinitialise; kernel completeness; interval 20; }\n");
    const Drift conservative = rotatingPatch("kernelCorrection completeness;\nmomentumGradient conservative;\n"
                                             "completenessCoeffs { minReciprocalCondition 0.1; }\n"
                                             "densityFilter { type reinitialise; kernel completeness; interval 20; }\n");
    for (const auto& [name, d] : {std::pair{"SPH-T", sphT}, {"mSPH-T-K consistent", consistent},
                                  {"mSPH-T-K conservative", conservative}}) {
        if (d.finished) std::printf("rotating patch, %-22s: angular momentum drift after 1 s = %+.3e\n", name, d.relativeDrift);
        else std::printf("rotating patch, %-22s: stopped at t = %.3f s: %s\n", name, d.endTime, d.error.c_str());
    }
    ASSERT_TRUE(sphT.finished) << sphT.error;
    ASSERT_TRUE(conservative.finished) << conservative.error;
    // Pressure forces conserve L exactly in both; viscous and SPS terms and
    // XSPH transport do not, but their effect on a smooth rotation is small.
    EXPECT_LT(std::abs(sphT.relativeDrift), 0.01);
    EXPECT_LT(std::abs(conservative.relativeDrift), 0.01);
}
