// The cell-linked neighbour search finds exactly the brute-force neighbours,
// in 2D and 3D, including particles exactly on cell edges and particles that
// moved by less than half the skin since the build.
#include "particles/CellList.hpp"
#include "particles/NeighbourList.hpp"

#include <gtest/gtest.h>

#include <numeric>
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

// The Verlet list: after a build it lists exactly the pairs within support +
// skin except boundary-boundary ones; while valid() it still holds every pair
// within the support; a sorted build orders by (cell, id) whatever the order
// it starts from.
namespace {

template <int dim>
ParticleSet<dim> randomParticles(std::size_t n, double size, unsigned seed) {
    ParticleSet<dim> P;
    std::mt19937 gen(seed);
    for (const auto& x : randomPoints<dim>(n, size, seed))
        P.add(x, Vector<dim>::Zero(), 1000, 1, gen() % 4 == 0 ? boundary : fluid);
    return P;
}

template <int dim>
std::set<std::size_t> listed(const NeighbourList<dim>& list, std::size_t a) {
    std::set<std::size_t> s;
    list.forEach(a, [&](std::size_t b) { EXPECT_TRUE(s.insert(b).second) << "listed twice"; });
    return s;
}

template <int dim>
void verletList(std::size_t n, double support, unsigned seed) {
    ParticleSet<dim> P = randomParticles<dim>(n, 1.0, seed);
    const double skin = 0.2 * support;
    NeighbourList<dim> list(skin);
    list.buildSorted(P, support);
    ASSERT_TRUE(list.valid(P, support));
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {
        std::set<std::size_t> expected;
        for (std::size_t b = 0; b < P.size(); ++b)
            if ((P.x[a] - P.x[b]).norm() < support + skin && (P.type[a] == fluid || P.type[b] == fluid)) expected.insert(b);
        ASSERT_EQ(listed(list, a), expected) << "particle " << a;
        pairs += expected.size();
    }
    EXPECT_GT(pairs, 5 * P.size()) << "the test must have neighbours to find";

    // every particle moves by just under half the skin, in a random direction
    std::mt19937 gen(seed + 1);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (auto& x : P.x) {
        Vector<dim> d;
        for (int k = 0; k < dim; ++k) d[k] = unit(gen);
        x += 0.4999 * skin * d.normalized();
    }
    ASSERT_TRUE(list.valid(P, support));
    for (std::size_t a = 0; a < P.size(); ++a) {
        const auto found = listed(list, a);
        for (std::size_t b = 0; b < P.size(); ++b)
            if ((P.x[a] - P.x[b]).norm() < support && (P.type[a] == fluid || P.type[b] == fluid))
                ASSERT_TRUE(found.count(b)) << "pair (" << a << ", " << b << ") within the support is missing";
    }
    // a grown support uses up the skin as displacement does
    EXPECT_FALSE(list.valid(P, support + 0.01 * skin));
    P.x[0] += Vector<dim>::Constant(0.3 * skin);  // now beyond half the skin
    EXPECT_FALSE(list.valid(P, support));
    P.x.pop_back();
    EXPECT_FALSE(list.valid(P, support)) << "a list for other particles is never valid";
}

}  // namespace

TEST(NeighbourList, ListsExactlyThePairsWithinTheRadius2D) { verletList<2>(3000, 0.04, 11); }
TEST(NeighbourList, ListsExactlyThePairsWithinTheRadius3D) { verletList<3>(4000, 0.12, 12); }

TEST(NeighbourList, SortedBuildOrdersByCellAndId) {
    ParticleSet<3> P = randomParticles<3>(2000, 1.0, 13), Q = P;
    std::vector<std::size_t> reversed(Q.size());
    std::iota(reversed.rbegin(), reversed.rend(), 0);
    Q.permute(reversed);
    NeighbourList<3> a(0.01), b(0.01);
    a.buildSorted(P, 0.1);
    b.buildSorted(Q, 0.1);
    EXPECT_EQ(P.id, Q.id);
    EXPECT_EQ(P.x, Q.x);
    for (std::size_t i = 0; i < P.size(); ++i) {
        std::vector<std::size_t> la, lb;
        a.forEach(i, [&](std::size_t k) { la.push_back(k); });
        b.forEach(i, [&](std::size_t k) { lb.push_back(k); });
        ASSERT_EQ(la, lb) << "the lists are taken in the same order";
    }
}

// The list stores 2-byte steps between neighbours and escapes those that do not
// fit: an unsorted build of particles in random order (one step in seven beyond
// +-32767, 3e5 escapes) lists the same pairs as the cell list, each pair once above.
TEST(NeighbourList, LargeStepsAreEscaped) {
    const std::size_t n = 70000;
    ParticleSet<2> P = randomParticles<2>(n, 1.0, 14);
    const double support = 0.01, skin = 0.2 * support, R = support + skin;
    NeighbourList<2> list(skin);
    list.build(P, support);
    CellList<2> cells;
    cells.build(P.x, R);
    std::size_t pairs = 0, far = 0, upperPairs = 0;
    for (std::size_t a = 0; a < n; ++a) {
        std::set<std::size_t> expected;
        cells.forEachCandidate(a, [&](std::size_t b) {
            if ((P.x[a] - P.x[b]).norm() < R && (P.type[a] == fluid || P.type[b] == fluid)) expected.insert(b);
        });
        const auto found = listed(list, a);
        ASSERT_EQ(found, expected) << "particle " << a;
        pairs += expected.size();
        std::size_t prev = a;  // the steps as stored: from a, then from the entry before
        list.forEach(a, [&](std::size_t b) {
            far += (b > prev ? b - prev : prev - b) > 32767;
            prev = b;
        });
        list.forEachUpper(a, [&](std::size_t b) {
            ++upperPairs;
            EXPECT_TRUE(found.count(b)) << "upper entry " << b << " of " << a << " not in its list";
        });
    }
    EXPECT_GT(far, pairs / 10) << "the test must have steps that do not fit in 2 bytes";
    std::size_t selfPairs = 0;
    for (std::size_t a = 0; a < n; ++a) selfPairs += P.type[a] == fluid;
    EXPECT_EQ(2 * upperPairs, pairs - selfPairs) << "every pair of two particles once in the upper lists";
}

// fluidShare splits the particles among T threads in order, in whole blocks of the list, each
// with the same number of fluid particles to within one block (1024 particles), also where the
// fluid is all at one end of the order (a split by index would give one thread 5/6 of it).
TEST(NeighbourList, FluidSharesAreEqualWhereTheFluidIsAtOneEnd) {
    ParticleSet<3> P;
    std::mt19937 gen(15);
    const auto points = randomPoints<3>(30000, 1.0, 15);
    for (std::size_t i = 0; i < points.size(); ++i)
        P.add(points[i], Vector<3>::Zero(), 1000, 1, i < 15000 || gen() % 5 == 0 ? fluid : boundary);
    NeighbourList<3> list(0.01);
    list.build(P, 0.05);
    std::size_t fluidCount = 0;
    for (auto t : P.type) fluidCount += t == fluid;
    for (std::size_t T = 1; T <= 4; ++T) {
        std::size_t next = 0;
        for (std::size_t t = 0; t < T; ++t) {
            const auto [begin, end] = list.fluidShare(t, T, P.size());
            ASSERT_EQ(begin, next) << T << " threads: share " << t << " does not follow the one before";
            ASSERT_LE(begin, end);
            std::size_t f = 0;
            for (std::size_t a = begin; a < end; ++a) f += P.type[a] == fluid;
            EXPECT_NEAR(static_cast<double>(f), static_cast<double>(fluidCount) / T, 1024.0) << T << " threads, share " << t;
            next = end;
        }
        EXPECT_EQ(next, P.size()) << T << " threads: the shares miss the end";
    }
}

// The list's build visits only the half cells that reach within the radius
// (CellList::forEachAccepted) and lists each particle's neighbours in the order of
// the whole-cell walk, entry for entry: the pair sums, and so every result, are
// those of that walk. Checked for sorted and unsorted builds (the order within a
// cell is then not the index order), on random points, with walls alone over
// half the box (a wall particle's build skips the cells without fluid), on points
// exactly on cell and half-cell faces at exactly the radius from each other, in a
// cluster (many candidates per cell) and in a box too sparse for half cells.
namespace {

template <int dim>
void listsInWholeCellOrder(ParticleSet<dim> P, double support, double skin, bool sorted) {
    NeighbourList<dim> list(skin);
    if (sorted)
        list.buildSorted(P, support);
    else
        list.build(P, support);
    const double R = support + skin;
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {
        std::vector<std::size_t> expected, found;
        list.cells().forEachCandidate(a, [&](std::size_t b) {
            if ((P.x[a] - P.x[b]).squaredNorm() < R * R && (P.type[a] == fluid || P.type[b] == fluid)) expected.push_back(b);
        });
        list.forEach(a, [&](std::size_t b) { found.push_back(b); });
        ASSERT_EQ(found, expected) << "particle " << a << (sorted ? " (sorted build)" : " (unsorted build)");
        pairs += expected.size();
    }
    EXPECT_GT(pairs, 4 * P.size()) << "the test must have neighbours to find";
}

//- Particles at the points in a random index order, one in three a wall particle; with
//  `wallsAbove`, every particle above that x[0] is (walls far from any fluid).
template <int dim>
ParticleSet<dim> particlesAt(const std::vector<Vector<dim>>& points, unsigned seed, double wallsAbove = 1e30) {
    ParticleSet<dim> P;
    std::mt19937 gen(seed);
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), gen);  // an index order unrelated to the cells
    for (std::size_t i : order)
        P.add(points[i], Vector<dim>::Zero(), 1000, 1, gen() % 3 == 0 || points[i][0] > wallsAbove ? boundary : fluid);
    return P;
}

template <int dim>
void halfCellCases() {
    const double support = dim == 2 ? 0.04 : 0.1;
    for (bool sorted : {true, false}) {
        listsInWholeCellOrder(particlesAt(randomPoints<dim>(dim == 2 ? 3000 : 4000, 1.0, 21), 22), support, 0.2 * support, sorted);
        // walls alone over half the box: their cells hold no fluid
        listsInWholeCellOrder(particlesAt(randomPoints<dim>(dim == 2 ? 3000 : 4000, 1.0, 30), 31, 0.5), support, 0.2 * support, sorted);
        // faces: a lattice of spacing R / 4, so that points lie on cell and half-cell faces and at
        // exactly R, R / 2 ... from each other
        listsInWholeCellOrder(particlesAt(edgePoints<dim>(0.5 * support, dim == 2 ? 60 : 18), 23), support, 0, sorted);
        // a cluster: most points in a few cells (hundreds of candidates per cell)
        auto cluster = randomPoints<dim>(3000, 0.05, 24);
        for (const auto& x : randomPoints<dim>(300, 1.0, 25)) cluster.push_back(x);
        listsInWholeCellOrder(particlesAt(cluster, 26), 0.02, 0.004, sorted);
        // too sparse for half cells: two clumps far apart
        auto sparse = randomPoints<dim>(400, 0.1, 27);
        for (auto x : randomPoints<dim>(400, 0.1, 28)) sparse.push_back(x + Vector<dim>::Constant(5.0));
        listsInWholeCellOrder(particlesAt(sparse, 29), 0.02, 0.004, sorted);
    }
}

}  // namespace

TEST(NeighbourList, HalfCellsListInTheWholeCellOrder2D) { halfCellCases<2>(); }
TEST(NeighbourList, HalfCellsListInTheWholeCellOrder3D) { halfCellCases<3>(); }
