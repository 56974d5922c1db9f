// Each pair once: the uncorrected passes evaluate every pair once for both
// particles (NeighbourList::forEachOwner / forEachUpper). On a jittered fluid
// block in a wall box, with random velocities, densities and pressures, the
// rates must be those of the gather (every particle over all its neighbours,
// eachPairOnce false) to round-off, for every viscosity model, both momentum
// forms, density diffusion, the acoustic damper, the pair damping, variable h, free-slip walls with the backstop,
// and boundaries with and without continuity, without and with the kernel
// correction (each momentum form). An evaluation of continuity alone
// (Rates::continuity, a drift stage) writes bitwise the d rho/dt and U of the
// whole one, for every one of those settings. And the list behind it: every
// listed pair appears exactly once among the owners' upper neighbours, in
// the owner's slab or the next one.
#include "particles/ParticleGenerators.hpp"
#include "interaction/InteractionPass.hpp"
#include "particles/SphModels.hpp"
#include "kernels/CubicSpline.hpp"
#include "kernels/KernelAt.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <random>
#include <set>

using namespace msph;

namespace {

template <int dim>
struct Box {
    SphSettings<dim> s;
    ParticleSet<dim> P;
    NeighbourList<dim> neighbours;
    std::vector<double> p, c;

    explicit Box(int n) {
        const double dx = 0.01;
        s.dx = dx;
        s.h = 1.3 * dx;
        s.eta2 = 0.01 * s.h * s.h;
        s.eos = TaitEquation(1000, 20);
        s.g[dim - 1] = -9.81;
        s.kernel = "cubicSpline";
        std::mt19937 gen(3);
        std::uniform_real_distribution<double> u(-1, 1);
        const Vector<dim> lo = Vector<dim>::Zero(), hi = Vector<dim>::Constant(n * dx);
        for (auto x : fillBox<dim>(lo, hi, dx)) {
            for (int d = 0; d < dim; ++d) x[d] += 0.2 * dx * u(gen);
            Vector<dim> v;
            for (int d = 0; d < dim; ++d) v[d] = u(gen);
            P.add(x, v, 1000 * (1 + 0.02 * u(gen)), 1000 * std::pow(dx, dim) * (1 + 0.1 * u(gen)), fluid);
        }
        std::array<bool, 2 * dim> open{};
        open[2 * dim - 1] = true;
        for (const auto& x : wallBox<dim>(lo, hi, dx, 2, WallLayout::lattice, open))
            P.add(x, Vector<dim>::Zero(), 1000 * (1 + 0.02 * u(gen)), 1000 * std::pow(dx, dim), boundary);
        neighbours.setSkin(0.2 * s.h);
        neighbours.buildSorted(P, 1.1 * s.support * s.h);  // room for variable h at rho >= 0.98 rho0
        for (std::size_t a = 0; a < P.size(); ++a) {
            p.push_back(s.eos.pressure(P.rho[a]));
            c.push_back(s.eos.soundSpeed(P.rho[a]));
        }
    }

    struct Rates {
        std::vector<double> drhodt;
        std::vector<Vector<dim>> dudt, U;
        StepLimits limits;
        long fallbacks;
    };

    Rates run(const std::string& model, bool once, const std::string& correction = "none",
              msph::Rates what = msph::Rates::all) {
        const std::size_t n = P.size();
        Rates r{std::vector<double>(n, 7.0), std::vector<Vector<dim>>(n, Vector<dim>::Constant(7)),
                std::vector<Vector<dim>>(n, Vector<dim>::Constant(7)), {}, 0};
        s.eachPairOnce = once;
        const Dictionary turbulence =
            Dictionary::parse("model " + model + ";\nlaminarCoeffs { nu 1e-3; }\n", "turbulenceProperties");
        const auto* f = InteractionPass<dim>::table().find(s.kernel + "/" + model + "/" + correction);
        EXPECT_NE(f, nullptr);
        auto pass = (*f)(s, turbulence);
        PassOutput<dim> out{r.drhodt, r.dudt, r.U};
        pass->compute(PassInput<dim>{P, p, c, neighbours}, out, what);
        r.limits = out.limits;
        r.fallbacks = out.fallbacks;
        return r;
    }
};

//- The largest difference between the two evaluations, relative to each field's largest magnitude.
template <int dim>
void sameAsGather(Box<dim>& box, const std::string& model, const std::string& what,
                  const std::string& correction = "none") {
    const auto gather = box.run(model, false, correction), once = box.run(model, true, correction);
    double rhoScale = 0, uScale = 0, UScale = 0, rhoErr = 0, uErr = 0, UErr = 0;
    for (std::size_t a = 0; a < box.P.size(); ++a) {
        rhoScale = std::max(rhoScale, std::abs(gather.drhodt[a]));
        uScale = std::max(uScale, gather.dudt[a].norm());
        UScale = std::max(UScale, gather.U[a].norm());
        rhoErr = std::max(rhoErr, std::abs(gather.drhodt[a] - once.drhodt[a]));
        uErr = std::max(uErr, (gather.dudt[a] - once.dudt[a]).norm());
        UErr = std::max(UErr, (gather.U[a] - once.U[a]).norm());
    }
    const std::string where = std::to_string(dim) + "D " + model + ", " + correction + ", " + what;
    EXPECT_GT(rhoScale, 1) << where;
    if (correction != "none") {
        EXPECT_GT(once.fallbacks, 0) << where << ": the Shepard fall-back must be exercised";
        EXPECT_LT(once.fallbacks, static_cast<long>(box.P.size()) / 4) << where;
    }
    EXPECT_LT(rhoErr, 1e-12 * rhoScale) << where << ": d rho/dt";
    EXPECT_LT(uErr, 1e-12 * uScale) << where << ": du/dt";
    EXPECT_LT(UErr, 1e-12 * UScale) << where << ": U";
    EXPECT_NEAR(once.limits.dtCFL, gather.limits.dtCFL, 1e-14 * gather.limits.dtCFL) << where;
    EXPECT_NEAR(once.limits.maxForce, gather.limits.maxForce, 1e-12 * gather.limits.maxForce) << where;
    EXPECT_NEAR(once.limits.maxViscosity, gather.limits.maxViscosity, 1e-12 * gather.limits.maxViscosity) << where;
    // continuity alone: the same d rho/dt and U to the last bit, and the same fall-backs
    const auto continuity = box.run(model, true, correction, msph::Rates::continuity);
    long differ = 0;
    for (std::size_t a = 0; a < box.P.size(); ++a)
        differ += continuity.drhodt[a] != once.drhodt[a] || continuity.U[a] != once.U[a];
    EXPECT_EQ(differ, 0) << where << ": particles whose d rho/dt or U from continuity alone differ";
    EXPECT_EQ(continuity.fallbacks, once.fallbacks) << where;
}

template <int dim>
void everySetting(int n) {
    using Momentum = typename SphSettings<dim>::Momentum;
    using Diffusion = typename SphSettings<dim>::Diffusion;
    for (const char* model : {"artificial", "laminar", "laminarSPS"}) {
        Box<dim> box(n);
        sameAsGather(box, model, "consistent");
        box.s.momentum = Momentum::conservative;
        sameAsGather(box, model, "conservative");
        box.s.densityDiffusion = Diffusion::fourtakas;
        sameAsGather(box, model, "conservative, Fourtakas diffusion");
        box.s.variableH = true;
        sameAsGather(box, model, "variable h, diffusion");
        box.s.freeSlipWalls = true;
        box.s.wallBackstop = 0.7 * box.s.dx;
        sameAsGather(box, model, "variable h, diffusion, free slip, backstop");
        box.s.boundaryContinuity = false;
        sameAsGather(box, model, "variable h, diffusion, free slip, backstop, no boundary continuity");
        box.s.acousticDamper = 0.1;
        sameAsGather(box, model, "..., no boundary continuity, acoustic damper");
        box.s.variableH = false;
        box.s.momentum = Momentum::consistent;
        sameAsGather(box, model, "consistent, acoustic damper");
        box.s.continuityTransport = true;
        sameAsGather(box, model, "consistent, acoustic damper, continuity transport");
        box.s.boundaryContinuity = true;
        box.s.variableH = true;
        sameAsGather(box, model, "variable h, boundary continuity, continuity transport");
        if (std::string(model) == "laminarSPS") {  // the pair damping needs SPS's velocity gradient here
            box.s.pairDamping = 0.08;
            sameAsGather(box, model, "variable h, boundary continuity, continuity transport, pair damping");
        }
    }
    // the corrected passes (a threshold that makes some particles fall back to Shepard)
    for (const char* model : {"artificial", "laminar", "laminarSPS"}) {
        Box<dim> box(n);
        box.s.minReciprocalCondition = 0.1;
        for (Momentum m : {Momentum::consistent, Momentum::conservative, Momentum::stabilised}) {
            box.s.momentum = m;
            sameAsGather(box, model, "momentum form " + std::to_string(static_cast<int>(m)), "completeness");
        }
        box.s.densityDiffusion = Diffusion::fourtakas;
        box.s.variableH = true;
        box.s.freeSlipWalls = true;
        box.s.wallBackstop = 0.7 * box.s.dx;
        sameAsGather(box, model, "stabilised, variable h, diffusion, free slip, backstop", "completeness");
        box.s.acousticDamper = 0.1;
        sameAsGather(box, model, "stabilised, ..., acoustic damper", "completeness");
        box.s.momentum = Momentum::consistent;
        box.s.boundaryContinuity = false;
        sameAsGather(box, model, "consistent, ..., no boundary continuity, acoustic damper", "completeness");
        box.s.pairDamping = 0.08;
        sameAsGather(box, model, "consistent, ..., acoustic damper, pair damping", "completeness");
    }
}

//- d rho_a/dt against the time derivative of the summation density sum_b m_b W_ab when every
//  particle moves with the pass's U (central difference over +-delta U): with xsph { continuity
//  transport; } they agree, the density following the particles' spacing; with continuity on u,
//  the paper's, they differ by the XSPH term, and the fluid's volume drifts (doc/accuracy.md).
template <int dim>
void continuityFollowsTheMotion(int n) {
    Box<dim> box(n);
    box.s.boundaryContinuity = true;
    const KernelAt<CubicSpline<dim>, dim> kernel(box.s.h);
    const auto worst = [&](bool transport) {
        box.s.continuityTransport = transport;
        const auto r = box.run("artificial", true);
        const std::size_t N = box.P.size();
        const auto summation = [&](double delta, std::size_t a) {
            double rho = 0;
            for (std::size_t b = 0; b < N; ++b) {
                const Vector<dim> x_ab = (box.P.x[a] + delta * r.U[a]) - (box.P.x[b] + delta * r.U[b]);
                const double d2 = x_ab.squaredNorm();
                if (d2 < kernel.support2) rho += box.P.m[b] * kernel.W(std::sqrt(d2) * kernel.invh);
            }
            return rho;
        };
        const double delta = 1e-6 * box.s.dx;  // U is about 1 m/s: each particle moves 1e-6 dx
        double err = 0, scale = 0;
        for (std::size_t a = 0; a < N; ++a) {
            if (box.P.type[a] != fluid) continue;
            const double rate = (summation(delta, a) - summation(-delta, a)) / (2 * delta);
            err = std::max(err, std::abs(rate - r.drhodt[a]));
            scale = std::max(scale, std::abs(rate));
        }
        return err / scale;
    };
    const double transport = worst(true), velocity = worst(false);
    EXPECT_LT(transport, 1e-6) << dim << "D: continuity with U against the summation density's rate";
    EXPECT_GT(velocity, 0.05) << dim << "D: continuity with u should miss the rate by the XSPH term";
}

template <int dim>
void eachPairListedOnce(int n) {
    Box<dim> box(n);
    const auto& L = box.neighbours;
    std::set<std::pair<std::size_t, std::size_t>> listed, upper;
    long duplicates = 0, farSlab = 0;
    for (std::size_t a = 0; a < box.P.size(); ++a) {
        L.forEach(a, [&](std::size_t b) {
            if (b != a) listed.insert({std::min(a, b), std::max(a, b)});
        });
        L.forEachUpper(a, [&](std::size_t b) {
            duplicates += !upper.insert({std::min(a, b), std::max(a, b)}).second;
            const std::size_t sa = L.cells().slabOf(a), sb = L.cells().slabOf(b);
            farSlab += !(sb == sa || sb == sa + 1);
        });
    }
    EXPECT_GT(listed.size(), 5 * box.P.size());
    EXPECT_EQ(duplicates, 0);
    EXPECT_EQ(listed, upper);
    EXPECT_EQ(farSlab, 0) << "an upper neighbour outside its owner's slab and the next";
    EXPECT_GE(L.cells().slabs(), 4u);
    // forEachOwner visits every particle once
    std::vector<int> visits(box.P.size(), 0);
    L.forEachOwner([&](std::size_t a) { ++visits[a]; });
    EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), static_cast<long>(box.P.size()));
}

//- forEachOwner on 4 threads, owners slowed so that slabs overlap in time: no two owners
//  running at once touch a common particle (a or its upper neighbours), and every particle meets
//  its owners in the order of a serial sweep of the even slabs, then the odd ones.
template <int dim>
void ownersNeverShareAParticle(int n) {
    Box<dim> box(n);
    const auto& L = box.neighbours;
    const std::size_t N = box.P.size(), slabs = L.cells().slabs();
    ASSERT_GE(slabs, 4u);
    std::vector<std::vector<std::size_t>> expected(N), seen(N);
    const auto record = [&](std::vector<std::vector<std::size_t>>& log, std::size_t a) {
        log[a].push_back(a);
        L.forEachUpper(a, [&](std::size_t b) { log[b].push_back(a); });
    };
    for (std::size_t parity = 0; parity < 2; ++parity)
        for (std::size_t s = parity; s < slabs; s += 2) L.cells().forEachInSlab(s, [&](std::size_t a) { record(expected, a); });
    std::vector<std::atomic<int>> busy(N);
    std::atomic<long> shared{0};
    const auto claim = [&](std::size_t a, int by) {  // by = +1 takes a's particles (counting those taken), -1 frees them
        const auto take = [&](std::size_t b) { shared += busy[b].fetch_add(by) != 0 && by > 0; };
        take(a);
        L.forEachUpper(a, take);
    };
    const int threads = omp_get_max_threads();
    omp_set_num_threads(4);
    L.forEachOwner([&](std::size_t a) {
        claim(a, 1);
        record(seen, a);
        // every fourth slab slow (some 20 us per owner): a thread done with a fast even slab
        // reaches the odd ones while the slow slab beside them still runs
        volatile double x = 1;
        for (int k = 0, end = L.cells().slabOf(a) % 4 == 0 ? 6000 : 100; k < end; ++k) x = x * 1.0000001;
        claim(a, -1);
    });
    omp_set_num_threads(threads);
    EXPECT_EQ(shared.load(), 0) << "two owners running at once touched a common particle";
    EXPECT_EQ(seen, expected) << "a particle met its owners in another order than the serial sweep's";
}

}  // namespace

TEST(PairsOnce, OwnersNeverShareAParticleAndKeepTheSerialOrder2D) { ownersNeverShareAParticle<2>(30); }
TEST(PairsOnce, OwnersNeverShareAParticleAndKeepTheSerialOrder3D) { ownersNeverShareAParticle<3>(9); }
TEST(PairsOnce, RatesAreTheGathersToRoundOff2D) { everySetting<2>(30); }
TEST(PairsOnce, RatesAreTheGathersToRoundOff3D) { everySetting<3>(9); }
TEST(PairsOnce, ContinuityWithTransportFollowsTheParticles2D) { continuityFollowsTheMotion<2>(12); }
TEST(PairsOnce, ContinuityWithTransportFollowsTheParticles3D) { continuityFollowsTheMotion<3>(5); }
TEST(PairsOnce, EveryListedPairOnceInAdjacentSlabs2D) { eachPairListedOnce<2>(30); }
TEST(PairsOnce, EveryListedPairOnceInAdjacentSlabs3D) { eachPairListedOnce<3>(9); }
