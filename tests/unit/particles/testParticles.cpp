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
