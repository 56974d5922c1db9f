// mSPH: the model families a case selects by name, and what they exchange.
//
// Each family is an abstract base with a run-time selection table that lives
// once in msphParticles; the model libraries (msphKernels, msphTurbulence,
// msphBoundaries, msphSampling) register their types when a case loads them.
// Dispatch happens once per pass: an InteractionPass is a compiled variant for
// one (dimension, kernel, viscosity model) combination, chosen at start-up.
#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"
#include "particles/TaitEquation.hpp"

#include <cmath>
#include <functional>
#include <memory>
#include <string>

namespace msph {

//- What every model needs to know of the case, read once by the solver.
template <int dim>
struct SphSettings {
    double dx = 0;            // initial particle spacing [m]
    double h = 0;             // smoothing length [m] (hdx * dx)
    double rho0 = 1000;       // reference density [kg/m^3]
    TaitEquation eos;         // c0, B
    Vector<dim> g = Vector<dim>::Zero();
    double eta2 = 0;          // 0.01 h^2, keeps 1/r^2 finite
    double xsphEpsilon = 0.5; // paper Eq. 24
    std::string kernel;       // type name of the kernel
    double support = 2;       // kernel support radius / h
    bool variableH = false;   // h_a = h (rho0/rho_a)^(1/dim), h_ab = (h_a + h_b)/2
    bool conservativeMomentum = false;  // Bonet & Lok's pressure force (momentumGradient conservative)
    bool boundaryContinuity = true;     // boundary particles integrate continuity (false: the boundary model sets rho)
    bool freeSlipWalls = false;         // boundary { wallViscosity freeSlip; }: no viscous force from walls
    //- Density diffusion (delta-SPH), not in the paper: msphSchemes densityDiffusion.
    enum class Diffusion { none, molteniColagrossi, fourtakas } densityDiffusion = Diffusion::none;
    double delta = 0.1;
    double minReciprocalCondition = 1e-3;  // below it a moment matrix falls back to Shepard

    //- h_a; the constant h unless variableH.
    double smoothingLength(double rho_a) const {
        if (!variableH) return h;
        const double r = rho0 / rho_a;
        return h * (dim == 2 ? std::sqrt(r) : std::cbrt(r));
    }
};

//- A smoothing kernel W(r, h) for one dimension. Built-in kernels are also
//  small header-only types that the compiled passes inline; this interface is
//  for look-up by name, tests and tabulation.
class SmoothingKernel {
public:
    virtual ~SmoothingKernel() = default;
    virtual double support() const = 0;                    // radius / h
    virtual double W(double r, double h) const = 0;
    virtual double dWdr(double r, double h) const = 0;

    using Factory = std::function<std::unique_ptr<SmoothingKernel>(int dim)>;
    static Registry<Factory>& table();
    static std::unique_ptr<SmoothingKernel> New(const Dictionary& schemes, int dim);
};

//- The state a pass reads.
template <int dim>
struct PassInput {
    const ParticleSet<dim>& particles;
    const std::vector<double>& p;  // pressure, per particle
    const std::vector<double>& c;  // sound speed, per particle
    const NeighbourList<dim>& neighbours;
};

//- What bounds the time step, from one evaluation of the rates.
struct StepLimits {
    double dtCFL = 0;         // min_a h/(c_a + sigma_a)   (Eq. 30)
    double maxForce = 0;      // max_a |du_a/dt|
    double maxViscosity = 0;  // max_a (nu + nu_t) of the laminar and SPS terms (0 for artificial viscosity)
};

//- What a pass writes: rates per particle and the time-step limits.
template <int dim>
struct PassOutput {
    std::vector<double>& drhodt;
    std::vector<Vector<dim>>& dudt;
    std::vector<Vector<dim>>& U;     // transport velocity (XSPH-smoothed)
    StepLimits limits;
    long fallbacks = 0;              // fluid particles whose moment matrix was ill-conditioned
};

//- The right-hand side of one stage: a gather pass where the models need
//  one (moment matrices, velocity gradient, smoothed velocity), then the fused
//  interaction pass (continuity, pressure, viscosity, XSPH; Eqs. 8-9, 14-24).
template <int dim>
class InteractionPass {
public:
    virtual ~InteractionPass() = default;
    virtual void compute(const PassInput<dim>& in, PassOutput<dim>& out) = 0;
    //- Whether it builds moment matrices (and so can fall back to Shepard).
    virtual bool usesMomentMatrices() const { return false; }
    //- What it keeps per particle between its passes (h, C_a, U, stress) [bytes].
    virtual std::size_t bytesPerParticle() const { return 0; }

    using Factory =
        std::function<std::unique_ptr<InteractionPass>(const SphSettings<dim>&, const Dictionary& turbulence)>;
    //- Keyed "<kernel>/<viscosity model>/<kernel correction>".
    static Registry<Factory>& table();
    //- The compiled variant for the kernel and kernelCorrection of
    //  msphSchemes and the `model` of constant/turbulenceProperties; errors
    //  list the valid names of each.
    static std::unique_ptr<InteractionPass> New(const SphSettings<dim>& settings, const Dictionary& schemes,
                                                const Dictionary& turbulence);
};

//- Density re-initialisation of fluid particles (Eq. 31), a pass of its own
//  on the state after a full step. Returns the number of fallbacks.
template <int dim>
class DensityFilter {
public:
    virtual ~DensityFilter() = default;
    virtual long apply(ParticleSet<dim>& particles, const NeighbourList<dim>& neighbours) = 0;

    using Factory = std::function<std::unique_ptr<DensityFilter>(const SphSettings<dim>&)>;
    //- Keyed "<kernel>/<filter kernel>" (shepard | completeness).
    static Registry<Factory>& table();
    //- From msphSchemes' densityFilter { type reinitialise; kernel ...; }.
    static std::unique_ptr<DensityFilter> New(const SphSettings<dim>& settings, const Dictionary& filterDict);
};

//- Boundary treatment: a pre-pass before each evaluation of the rates (wall
//  density and pressure from the fluid, where the model needs it) and a
//  correction after each update (e.g. density clamp).
template <int dim>
class BoundaryModel {
public:
    virtual ~BoundaryModel() = default;
    virtual void correct(ParticleSet<dim>& particles) const = 0;

    //- Whether boundary particles integrate continuity (dynamic boundaries)
    //  or take their density from prePass.
    virtual bool integratesDensity() const { return true; }
    //- Sets the boundary particles' density from the fluid around them; `p`
    //  holds every particle's pressure at the current state.
    virtual void prePass(ParticleSet<dim>& /*particles*/, const std::vector<double>& /*p*/,
                         const NeighbourList<dim>& /*neighbours*/) {}

    using Factory = std::function<std::unique_ptr<BoundaryModel>(const SphSettings<dim>&, const Dictionary& dict)>;
    static Registry<Factory>& table();
    static std::unique_ptr<BoundaryModel> New(const SphSettings<dim>& settings, const Dictionary& dict);
};

//- What a function object sees after each step.
template <int dim>
struct SolverView {
    const ParticleSet<dim>& particles;
    const std::vector<double>& p;
    const NeighbourList<dim>& neighbours;
    const SphSettings<dim>& settings;
    double time;
    long step;
};

//- Run-time post-processing (probes, gauges, the surge front), configured in
//  system/probesDict; writes postProcessing/<name>/<startTime>/<file>.dat.
template <int dim>
class FunctionObject {
public:
    virtual ~FunctionObject() = default;
    virtual void execute(const SolverView<dim>& view) = 0;

    struct Context {
        std::string name;           // the sub-dictionary's keyword
        std::string outputDir;      // postProcessing/<name>/<startTime>
        const SphSettings<dim>& settings;
        Vector<dim> domainMin, domainMax;  // where particles may be
        bool everyCall = false;     // sample at every execute (probeSample), whatever the interval
    };
    using Factory = std::function<std::unique_ptr<FunctionObject>(const Context&, const Dictionary& dict)>;
    static Registry<Factory>& table();

    //- One function object per sub-dictionary of `dict` (system/probesDict),
    //  writing under <caseDir>/postProcessing/<name>/<startName>.
    static std::vector<std::unique_ptr<FunctionObject>> New(const Dictionary& dict, const std::string& caseDir,
                                                            const std::string& startName, const Context& common);
};

extern template class InteractionPass<2>;
extern template class InteractionPass<3>;
extern template class DensityFilter<2>;
extern template class DensityFilter<3>;
extern template class BoundaryModel<2>;
extern template class BoundaryModel<3>;
extern template class FunctionObject<2>;
extern template class FunctionObject<3>;

}  // namespace msph
