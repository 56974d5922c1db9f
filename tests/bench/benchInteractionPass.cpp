// Time per particle of one right-hand side (gather pass where needed, then the
// fused pass: continuity, momentum, viscosity, XSPH) on a perturbed still-water block with walls,
// 2D and 3D, cubic spline, h = 1.25 dx. A right-hand side of the
// predictor-corrector is one such pass; a step is two.
#include "particles/ParticleGenerators.hpp"
#include "particles/SphModels.hpp"

#include <benchmark/benchmark.h>

#include "core/Libraries.hpp"

#include <random>

using namespace msph;

namespace {

template <int dim>
void interactionPass(benchmark::State& state, const std::string& model, const std::string& correction) {
    const int n = static_cast<int>(state.range(0));  // fluid particles along each axis
    const double dx = 0.01;
    SphSettings<dim> s;
    s.dx = dx;
    s.h = 1.25 * dx;
    s.eta2 = 0.01 * s.h * s.h;
    s.eos = TaitEquation(1000, 20);
    s.g[dim - 1] = -9.81;
    s.kernel = "cubicSpline";
    s.conservativeMomentum = correction == "completeness";
    s.minReciprocalCondition = 0.1;
    const Dictionary turbulence = Dictionary::parse("model " + model + ";", "bench");
    std::string error;
    const auto* factory = loadLibrary("msphTurbulence", error) ? InteractionPass<dim>::table().find("cubicSpline/" + model + "/" + correction) : nullptr;
    if (!factory) {
        state.SkipWithError(("cannot load msphTurbulence: " + error).c_str());
        return;
    }
    const auto pass = (*factory)(s, turbulence);

    ParticleSet<dim> P;
    Vector<dim> lo = Vector<dim>::Zero(), hi = Vector<dim>::Constant(n * dx);
    std::mt19937 gen(1);
    std::uniform_real_distribution<double> jitter(-0.05 * dx, 0.05 * dx);
    for (auto x : fillBox<dim>(lo, hi, dx)) {
        for (int d = 0; d < dim; ++d) x[d] += jitter(gen);
        P.add(x, Vector<dim>::Constant(jitter(gen) * 10), 1000 + jitter(gen) * 100, 1000 * std::pow(dx, dim), fluid);
    }
    std::array<bool, 2 * dim> open{};
    open[2 * dim - 1] = true;
    for (const auto& x : wallBox<dim>(lo, hi, dx, 2, WallLayout::lattice, open))
        P.add(x, Vector<dim>::Zero(), 1000, 1000 * std::pow(dx, dim), boundary);

    NeighbourList<dim> neighbours(0.2 * s.h);
    neighbours.buildSorted(P, 2 * s.h);
    std::vector<double> p(P.size()), c(P.size()), drho(P.size());
    for (std::size_t a = 0; a < P.size(); ++a) {
        p[a] = s.eos.pressure(P.rho[a]);
        c[a] = s.eos.soundSpeed(P.rho[a]);
    }
    std::vector<Vector<dim>> dudt(P.size()), U(P.size());
    PassOutput<dim> out{drho, dudt, U};
    for (auto _ : state) {
        pass->compute(PassInput<dim>{P, p, c, neighbours}, out);
        benchmark::DoNotOptimize(drho.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(P.size()));
    state.counters["particles"] = static_cast<double>(P.size());
}

}  // namespace

void pass2D(benchmark::State& state, const char* model, const char* correction) {
    interactionPass<2>(state, model, correction);
}
void pass3D(benchmark::State& state, const char* model, const char* correction) {
    interactionPass<3>(state, model, correction);
}

// SPH: artificial viscosity; SPH-T: laminar + SPS; mSPH-T-K: laminar + SPS with the
// completeness correction (the gather pass and the fused pass), conservative form.
BENCHMARK_CAPTURE(pass2D, SPH, "artificial", "none")->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(pass2D, SPH_T, "laminarSPS", "none")->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(pass2D, mSPH_T_K, "laminarSPS", "completeness")->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(pass3D, SPH, "artificial", "none")->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(pass3D, mSPH_T_K, "laminarSPS", "completeness")->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
