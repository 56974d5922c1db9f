// The cell-linked neighbour search finds exactly the brute-force neighbours,
// in 2D and 3D, including particles exactly on cell edges and particles that
// moved by less than half the skin since the build.
#include "particles/CellList.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace msph;

namespace {

template <int dim>
void checkAgainstBruteForce(std::vector<Vector<dim>> x, double radius, double skin, double move) {
    CellList<dim> cells;
    cells.build(x, radius + skin);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> unit(-1, 1);
    // move every particle by up to `move` after the build
    for (auto& xa : x) {
        Vector<dim> d;
        for (int k = 0; k < dim; ++k) d[k] = unit(gen);
        xa += move * d.normalized();
    }
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < x.size(); ++a) {
        std::set<std::size_t> found, expected;
        cells.forEachCandidate(a, [&](std::size_t b) {
            if ((x[a] - x[b]).norm() < radius) found.insert(b);
        });
        for (std::size_t b = 0; b < x.size(); ++b)
            if ((x[a] - x[b]).norm() < radius) expected.insert(b);
        ASSERT_EQ(found, expected) << "particle " << a;
        pairs += expected.size();
    }
    EXPECT_GT(pairs, 2 * x.size()) << "the test must have neighbours to find";
}

template <int dim>
std::vector<Vector<dim>> randomPoints(std::size_t n, double size, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0, size);
    std::vector<Vector<dim>> x(n);
    for (auto& xa : x)
        for (int d = 0; d < dim; ++d) xa[d] = u(gen);
    return x;
}

// Points on the lattice of cell edges (multiples of the cell size) and at
// exactly the search radius from each other.
template <int dim>
std::vector<Vector<dim>> edgePoints(double cell, int n) {
    std::vector<Vector<dim>> x;
    const int nz = dim == 3 ? n : 1;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                Vector<dim> p;
                p[0] = i * cell * 0.5;
                p[1] = j * cell * 0.5;
                if constexpr (dim == 3) p[2] = k * cell * 0.5;
                x.push_back(p);
            }
    return x;
}

}  // namespace

TEST(CellList, MatchesBruteForce2D) {
    checkAgainstBruteForce<2>(randomPoints<2>(3000, 1.0, 1), 0.04, 0.0, 0.0);
    checkAgainstBruteForce<2>(randomPoints<2>(3000, 1.0, 2), 0.04, 0.008, 0.0039);
    checkAgainstBruteForce<2>(edgePoints<2>(0.05, 30), 0.05, 0.0, 0.0);
}

TEST(CellList, MatchesBruteForce3D) {
    checkAgainstBruteForce<3>(randomPoints<3>(4000, 1.0, 3), 0.12, 0.0, 0.0);
    checkAgainstBruteForce<3>(randomPoints<3>(4000, 1.0, 4), 0.12, 0.024, 0.0119);
    checkAgainstBruteForce<3>(edgePoints<3>(0.1, 12), 0.1, 0.0, 0.0);
}

TEST(CellList, SortingKeepsNeighbours) {
    auto x = randomPoints<2>(500, 1.0, 5);
    CellList<2> cells;
    cells.build(x, 0.1);
    std::vector<Vector<2>> sorted(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) sorted[i] = x[cells.cellOrder()[i]];
    cells.particlesWereSorted();
    for (std::size_t a = 0; a < sorted.size(); ++a) {
        std::size_t found = 0, expected = 0;
        cells.forEachCandidate(a, [&](std::size_t b) { found += (sorted[a] - sorted[b]).norm() < 0.1; });
        for (std::size_t b = 0; b < sorted.size(); ++b) expected += (sorted[a] - sorted[b]).norm() < 0.1;
        ASSERT_EQ(found, expected);
    }
}
