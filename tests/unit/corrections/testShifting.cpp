// Fickian particle shifting (corrections/ParticleShifting.hpp): it leaves a
// lattice where it is, finds the free surface and leaves it, regularises a
// disordered patch, pushes fluid off a wall and never through it, and its
// dictionary errors name file, line and key.
#include "PassFixture.hpp"
#include "core/Error.hpp"
#include "kernels/CubicSpline.hpp"
#include "kernels/KernelAt.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace msph;
using msph::test::Patch;

namespace {

template <int dim>
std::unique_ptr<ParticleShifting<dim>> fickian(const SphSettings<dim>& s, const std::string& coeffs = "") {
    std::string error;
    EXPECT_TRUE(loadLibrary("msphCorrections", error)) << error;
    return ParticleShifting<dim>::New(s, Dictionary::parse("particleShifting { type fickian; " + coeffs + " }",
                                                            "system/msphSchemes"));
}

//- Every particle moves at speed 1 along x; dt such that |u| dt = 0.1 dx.
template <int dim>
void moveAll(Patch<dim>& patch) {
    for (auto& u : patch.P.u) u = Vector<dim>::UnitX();
}

//- std / mean of the kernel sum sum_b V_b W_ab over the particles `margin` dx inside the block.
template <int dim>
double disorder(const Patch<dim>& patch, int n, int margin) {
    const KernelAt<CubicSpline<dim>, dim> k(patch.s.h);
    double sum = 0, sum2 = 0;
    long count = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        if (!patch.deepInside(a, n, margin)) continue;
        double C = 0;
        patch.neighbours.forEach(a, [&](std::size_t b) {
            const double r2 = (patch.P.x[a] - patch.P.x[b]).squaredNorm();
            if (r2 < k.support2) C += patch.P.m[b] / patch.P.rho[b] * k.W(std::sqrt(r2) * k.invh);
        });
        sum += C;
        sum2 += C * C;
        ++count;
    }
    const double mean = sum / count;
    return std::sqrt(std::max(0.0, sum2 / count - mean * mean)) / mean;
}

template <int dim>
void latticeStaysAndSurfaceIsFound(int n) {
    Patch<dim> patch(n, 0.0);
    moveAll(patch);
    const ParticleSet<dim> before = patch.P;
    const long surface = fickian<dim>(patch.s)->apply(patch.P, patch.neighbours, 0.1 * patch.s.dx);
    // The outermost layer (div r about dim/2) is at the surface and stays; the
    // second layer (div r close to dim) is not, but where it is near two or
    // more faces (its edges and corners) it may be.
    long outer = 0, secondEdges = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        const double moved = (patch.P.x[a] - before.x[a]).norm();
        int faces = 0;
        for (int d = 0; d < dim; ++d)
            faces += before.x[a][d] < 0.75 * patch.s.dx || before.x[a][d] > (n - 0.75) * patch.s.dx;
        if (faces > 0) {
            ++outer;
            EXPECT_EQ(moved, 0.0) << "a surface particle moved";
        } else if (patch.facesNear(a, n) == 1) {
            EXPECT_GT(moved, 0.0) << "a particle of the second layer, away from edges, was taken for surface";
        } else if (patch.facesNear(a, n) > 1) {
            ++secondEdges;
        } else if (patch.deepInside(a, n, 3)) {
            EXPECT_LT(moved, 1e-12 * patch.s.dx) << "an interior lattice particle moved";
        }
    }
    EXPECT_GE(surface, outer) << "particles found at the free surface";
    EXPECT_LE(surface, outer + secondEdges) << "particles found at the free surface";
}

template <int dim>
void regularisesADisorderedPatch(int n) {
    Patch<dim> patch(n, 0.25, 7);
    moveAll(patch);
    const auto shifting = fickian<dim>(patch.s);
    const double start = disorder(patch, n, 3);
    double largest = 0;
    for (int i = 0; i < 20; ++i) {
        const ParticleSet<dim> before = patch.P;
        shifting->apply(patch.P, patch.neighbours, 0.1 * patch.s.dx);
        for (std::size_t a = 0; a < patch.P.size(); ++a) largest = std::max(largest, (patch.P.x[a] - before.x[a]).norm());
        patch.neighbours.build(patch.P, 2 * patch.s.h);
    }
    const double end = disorder(patch, n, 3);
    std::printf("%dD: disorder (std/mean of sum V W inside) %.4f -> %.4f after 20 shifts; largest shift %.3f dx\n", dim,
                start, end, largest / patch.s.dx);
    EXPECT_LT(end, 0.5 * start);
    EXPECT_LE(largest, 0.1 * patch.s.dx * (1 + 1e-12));  // the cap
}

}  // namespace

TEST(ParticleShifting, LatticeStaysAndSurfaceIsLeft2D) { latticeStaysAndSurfaceIsFound<2>(12); }
TEST(ParticleShifting, LatticeStaysAndSurfaceIsLeft3D) { latticeStaysAndSurfaceIsFound<3>(8); }
TEST(ParticleShifting, RegularisesADisorderedPatch2D) { regularisesADisorderedPatch<2>(16); }
TEST(ParticleShifting, RegularisesADisorderedPatch3D) { regularisesADisorderedPatch<3>(10); }

TEST(ParticleShifting, NoShiftLongerThanATenthOfDx) {
    // |u| dt = 2 dx on a disordered patch: A h |u| dt |grad C| would be about dx.
    Patch<2> patch(12, 0.25, 3);
    moveAll(patch);
    const ParticleSet<2> before = patch.P;
    fickian<2>(patch.s)->apply(patch.P, patch.neighbours, 2 * patch.s.dx);
    double largest = 0;
    long capped = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        const double moved = (patch.P.x[a] - before.x[a]).norm();
        largest = std::max(largest, moved);
        capped += moved > 0.1 * patch.s.dx * (1 - 1e-12);
    }
    EXPECT_NEAR(largest, 0.1 * patch.s.dx, 1e-12 * patch.s.dx);
    EXPECT_GT(capped, 10);
}

TEST(ParticleShifting, DensityAndVelocityFollowTheShift) {
    // Linear rho and u on a disordered patch: with correctFields (the default) a shifted
    // particle takes the fields at its new place, to the plain gradient's error;
    // without, it keeps its old values (an error of delta r . grad).
    for (const bool correct : {true, false}) {
        Patch<2> patch(16, 0.25, 5);
        const Vector<2> gRho(300, -200);
        Eigen::Matrix2d B;
        B << 1, 2, -3, 0.5;
        for (std::size_t a = 0; a < patch.P.size(); ++a) {
            patch.P.rho[a] = 1000 + gRho.dot(patch.P.x[a]);
            patch.P.m[a] = patch.P.rho[a] * patch.s.dx * patch.s.dx;
            patch.P.u[a] = B * patch.P.x[a] + Vector<2>(1, 0);
        }
        const ParticleSet<2> before = patch.P;
        fickian<2>(patch.s, correct ? "" : "correctFields no;")->apply(patch.P, patch.neighbours, 0.2 * patch.s.dx);
        double errRho = 0, errU = 0, moved = 0;
        for (std::size_t a = 0; a < patch.P.size(); ++a) {
            if (!patch.deepInside(a, 16, 3)) continue;
            errRho += std::abs(patch.P.rho[a] - (1000 + gRho.dot(patch.P.x[a])));
            errU += (patch.P.u[a] - (B * patch.P.x[a] + Vector<2>(1, 0))).norm();
            moved += (patch.P.x[a] - before.x[a]).norm();
        }
        const double scaleRho = moved * gRho.norm(), scaleU = moved * B.norm();  // the error without correction, at most
        std::printf("correctFields %s: mean |rho error| %.3g, |u error| %.3g of |delta r| |grad|\n", correct ? "yes" : "no",
                    errRho / scaleRho, errU / scaleU);
        if (correct) {
            EXPECT_LT(errRho, 0.2 * scaleRho);
            EXPECT_LT(errU, 0.2 * scaleU);
        } else {
            EXPECT_GT(errRho, 0.4 * scaleRho);
        }
    }
}

//- A fluid block whose bottom row sits 0.6 dx above the top row of a wall (three boundary layers).
Patch<2> fluidOnAWall() {
    Patch<2> patch(12, 0.0);
    const double dx = patch.s.dx;
    for (auto& x : patch.P.x) x[1] += 0.6 * dx - 0.5 * dx;  // fillBox starts half a spacing in
    for (int layer = 0; layer < 3; ++layer)
        for (int i = -3; i < 15; ++i)
            patch.P.add(Vector<2>(i * dx + 0.5 * dx, -layer * dx), Vector<2>::Zero(), 1000, 1000 * dx * dx, boundary);
    moveAll(patch);
    for (std::size_t a = 0; a < patch.P.size(); ++a)
        if (patch.P.type[a] == boundary) patch.P.u[a].setZero();
    patch.neighbours.build(patch.P, 2 * patch.s.h);
    return patch;
}

TEST(ParticleShifting, PushesFluidOffAWallNeverThrough) {
    // The bottom row is crowded from below and moves up.
    Patch<2> patch = fluidOnAWall();
    const double dx = patch.s.dx;
    const ParticleSet<2> before = patch.P;
    fickian<2>(patch.s)->apply(patch.P, patch.neighbours, 0.1 * dx);
    long bottom = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        if (patch.P.type[a] == boundary) {
            EXPECT_EQ(patch.P.x[a], before.x[a]) << "a boundary particle moved";
            continue;
        }
        const bool firstRow = before.x[a][1] < dx && before.x[a][0] > 2 * dx && before.x[a][0] < 10 * dx;
        if (!firstRow) continue;
        ++bottom;
        EXPECT_GT(patch.P.x[a][1], before.x[a][1]) << "a fluid particle next to the wall moved towards it";
    }
    EXPECT_GT(bottom, 5);
}

TEST(ParticleShifting, NearWallsNoLeavesFluidNextToAWall) {
    // nearWalls no (DualSPHysics' "ignore bound"): fluid within a boundary particle's support stays.
    Patch<2> patch = fluidOnAWall();
    const double dx = patch.s.dx;
    for (std::size_t a = 0; a < patch.P.size(); ++a)  // some disorder higher up, to be shifted
        if (patch.P.type[a] == fluid && patch.P.x[a][1] > 4 * dx) patch.P.x[a][0] += 0.2 * dx * std::sin(11.0 * a);
    patch.neighbours.build(patch.P, 2 * patch.s.h);
    const ParticleSet<2> before = patch.P;
    fickian<2>(patch.s, "nearWalls no;")->apply(patch.P, patch.neighbours, 0.1 * dx);
    long near = 0, movedAbove = 0;
    for (std::size_t a = 0; a < patch.P.size(); ++a) {
        if (patch.P.type[a] != fluid) continue;
        const double moved = (patch.P.x[a] - before.x[a]).norm();
        if (before.x[a][1] < 2 * patch.s.h) {  // a wall row within the support
            ++near;
            EXPECT_EQ(moved, 0.0) << "fluid next to the wall moved";
        } else if (before.x[a][1] > 5 * dx && before.x[a][1] < 9 * dx) {
            movedAbove += moved > 0;
        }
    }
    EXPECT_GT(near, 20);
    EXPECT_GT(movedAbove, 10);
}

TEST(ParticleShifting, BadEntriesNameFileLineAndKey) {
    SphSettings<2> s;
    s.kernel = "cubicSpline";
    auto message = [&](const std::string& text) {
        std::string error;
        EXPECT_TRUE(loadLibrary("msphCorrections", error)) << error;
        try {
            ParticleShifting<2>::New(s, Dictionary::parse(text, "system/msphSchemes"));
        } catch (const FatalError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    std::string m = message("CFL 0.3;\nparticleShifting { type fick; }\n");
    EXPECT_NE(m.find("system/msphSchemes:2: type: unknown particle-shifting model 'fick'"), std::string::npos) << m;
    EXPECT_NE(m.find("none fickian"), std::string::npos) << m;
    m = message("particleShifting\n{\n    type fickian;\n    freeSurface 2.5;\n}\n");
    EXPECT_NE(m.find("system/msphSchemes:4: freeSurface: must be below 2"), std::string::npos) << m;
    m = message("particleShifting { type fickian; coefficient -1; }\n");
    EXPECT_NE(m.find("coefficient"), std::string::npos) << m;
    m = message("particleShifting { type fickian; coeficient 2; }\n");
    EXPECT_NE(m.find("coeficient"), std::string::npos) << m;
    EXPECT_EQ(ParticleShifting<2>::New(s, Dictionary::parse("particleShifting { type none; }", "msphSchemes")), nullptr);
}
