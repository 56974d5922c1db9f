// Tait equation of state and the particle generators.
#include "particles/ParticleGenerators.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/TaitEquation.hpp"

#include <gtest/gtest.h>

using namespace msph;

TEST(TaitEquation, RoundTripAndConstants) {
    const TaitEquation eos(1000, 24);
    EXPECT_DOUBLE_EQ(eos.B, 24.0 * 24.0 * 1000 / 7);
    EXPECT_DOUBLE_EQ(eos.pressure(1000), 0);
    EXPECT_DOUBLE_EQ(eos.soundSpeed(1000), 24);
    for (double p : {-2000.0, 0.0, 1.0, 1121.3, 5e4}) EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * (1 + std::abs(p)));
    for (double rho : {990.0, 1000.0, 1012.5, 1100.0}) {
        EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10 * rho);
        EXPECT_NEAR(eos.pressure(rho), eos.B * (std::pow(rho / 1000, 7) - 1), 1e-9 * eos.B);
        EXPECT_NEAR(eos.soundSpeed(rho), 24 * std::pow(rho / 1000, 3), 1e-12);
    }
}

TEST(Generators, FluidBoxLattice) {
    const double dx = 0.1;
    const auto x = fillBox<2>(Vector<2>(0, 0), Vector<2>(1.2, 2.4), dx);
    ASSERT_EQ(x.size(), 12u * 24u);
    EXPECT_NEAR(x.front()[0], 0.05, 1e-12) << "first particle dx/2 from the face";
    EXPECT_NEAR(x.back()[1], 2.35, 1e-12);
    EXPECT_EQ(fillBox<3>(Vector<3>(0, 0, 0), Vector<3>(0.3, 0.4, 0.5), dx).size(), 60u);
}

namespace {
template <int dim>
double minSpacing(const std::vector<Vector<dim>>& x) {
    double m = 1e300;
    for (std::size_t a = 0; a < x.size(); ++a)
        for (std::size_t b = a + 1; b < x.size(); ++b) m = std::min(m, (x[a] - x[b]).norm());
    return m;
}
}  // namespace

TEST(Generators, LatticeWallsFillCornersWithoutDuplicates) {
    const double dx = 0.1;
    // 1 x 0.5 tank, 2 layers, open top: floor (10 + 4) * 2 + sides 5 * 2 * 2
    const auto x = wallBox<2>(Vector<2>(0, 0), Vector<2>(1, 0.5), dx, 2, WallLayout::lattice, {false, false, false, true});
    EXPECT_EQ(x.size(), 14u * 2u + 5u * 2u * 2u);
    EXPECT_NEAR(minSpacing(x), dx, 1e-9);
    for (const auto& p : x) {
        const bool inside = p[0] > 0 && p[0] < 1 && p[1] > 0;
        EXPECT_FALSE(inside) << "wall particle inside the tank at " << p.transpose();
    }
    // a closed 3D box: the shell of a (4 + 4)^3 block minus the 4^3 inside
    const auto y = wallBox<3>(Vector<3>(0, 0, 0), Vector<3>(0.4, 0.4, 0.4), dx, 2, WallLayout::lattice, {});
    EXPECT_EQ(y.size(), 8u * 8u * 8u - 4u * 4u * 4u);
}

TEST(Generators, StaggeredWallsAreTwiceAsDense) {
    const double dx = 0.1;
    const auto x = wallBox<2>(Vector<2>(0, 0), Vector<2>(1, 0.5), dx, 2, WallLayout::staggered, {false, false, false, true});
    EXPECT_NEAR(minSpacing(x), dx * std::sqrt(0.5), 1e-9) << "layers dx/2 apart, shifted dx/2 along";
    EXPECT_DOUBLE_EQ(wallMassFactor(WallLayout::staggered), 0.5);
    double floorFirst = 1e9;
    for (const auto& p : x) floorFirst = std::min(floorFirst, std::abs(p[1] + 0.05));
    EXPECT_LT(floorFirst, 1e-12) << "first layer dx/2 below the face";
}

TEST(Generators, SolidBoxIsFilledLayersDeepAndClearsTheFluid) {
    const double dx = 0.1;
    // a 3D solid 0.8 x 0.6 x 1.05 (8 x 6 x 10 rows, 0.05 spare along z), 2 layers: the block minus its 4 x 2 x 6 core
    const Vector<3> lo(0, 0, 0), hi(0.8, 0.6, 1.05);
    const auto x = solidBox<3>(lo, hi, dx, 2, {});
    EXPECT_EQ(x.size(), 8u * 6u * 10u - 4u * 2u * 6u);
    EXPECT_NEAR(minSpacing(x), dx, 1e-9);
    double zMin = 1e9, zMax = -1e9;
    for (const auto& p : x) {
        for (int d = 0; d < 3; ++d) {
            EXPECT_GT(p[d], lo[d]) << "inside the body";
            EXPECT_LT(p[d], hi[d]);
        }
        zMin = std::min(zMin, p[2]);
        zMax = std::max(zMax, p[2]);
    }
    EXPECT_NEAR(zMin, 0.075, 1e-12) << "centred: the spare 0.05 split between the two faces";
    EXPECT_NEAR(hi[2] - zMax, 0.075, 1e-12);
    // a thin body is filled through; an open face (on a floor) has no layers under it
    EXPECT_EQ(solidBox<2>(Vector<2>(0, 0), Vector<2>(0.3, 0.2), dx, 3, {}).size(), 6u);
    EXPECT_EQ(solidBox<2>(Vector<2>(0, 0), Vector<2>(1, 1), dx, 2, {false, false, true, false}).size(),
              100u - 6u * 8u);
    // fluid is cleared inside the body and within dx/2 of its faces, kept beyond
    const Vector<2> a(0.3, 0), b(0.5, 0.2);
    EXPECT_TRUE(clearedBySolid<2>(Vector<2>(0.4, 0.1), a, b, dx));
    EXPECT_TRUE(clearedBySolid<2>(Vector<2>(0.26, 0.1), a, b, dx));
    EXPECT_TRUE(clearedBySolid<2>(Vector<2>(0.54, 0.24), a, b, dx));
    EXPECT_FALSE(clearedBySolid<2>(Vector<2>(0.25, 0.1), a, b, dx)) << "dx/2 off the face, as fluid sits off a tank's";
    EXPECT_FALSE(clearedBySolid<2>(Vector<2>(0.4, 0.25), a, b, dx));
    EXPECT_FALSE(clearedBySolid<2>(Vector<2>(0.56, 0.1), a, b, dx));
}
