// mSPH: the interaction-pass family: what a pass reads and writes, its interface and selector.
//
// A pass is a compiled variant for one (dimension, kernel, viscosity model,
// kernel correction) combination, chosen once at start-up; every other
// setting is branched once per pass. This library (msphInteraction, linked
// into msphFoam) owns the interface, the selection and the built-in variants.
#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/NeighbourList.hpp"
#include "particles/SphSettings.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace msph {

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

//- What an evaluation produces: every rate, or only continuity's, d rho/dt and the transport
//  velocity U (a time scheme's drift stage, which moves x and rho only). With `continuity` the pass
//  writes neither du/dt nor the limits and skips what only they need (the SPS stress, also in the
//  correction's gather; the pressure and viscous terms of each pair; the acoustic damper);
//  what it writes is bitwise what `all` writes.
enum class Rates { all, continuity };

//- The right-hand side of one stage: a gather pass where the models need
//  one (moment matrices, velocity gradient, smoothed velocity), then the fused
//  interaction pass (continuity, pressure, viscosity, XSPH; Eqs. 8-9, 14-24).
template <int dim>
class InteractionPass {
public:
    virtual ~InteractionPass() = default;
    virtual void compute(const PassInput<dim>& in, PassOutput<dim>& out, Rates rates = Rates::all) = 0;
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

extern template class InteractionPass<2>;
extern template class InteractionPass<3>;

}  // namespace msph
