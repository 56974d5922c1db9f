// mSPH: what every model needs to know of the case (read by readSphSettings).
#pragma once

#include "particles/TaitEquation.hpp"
#include "particles/Vector.hpp"

#include <cmath>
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
    //- msphSchemes xsph { continuity transport; }, not in the paper: continuity takes U, the velocity
    //  the particles move with, in the uncorrected methods too (the corrected ones always do), so that
    //  the density follows the particles' spacing (with u, XSPH moves the particles where continuity
    //  does not see them go, and the fluid's volume drifts: doc/accuracy.md, "Volume").
    bool continuityTransport = false;
    std::string kernel;       // type name of the kernel
    double support = 2;       // kernel support radius / h
    bool variableH = false;   // h_a = h (rho0/rho_a)^(1/dim), h_ab = (h_a + h_b)/2
    //- The pressure force with a corrected gradient (msphSchemes momentumGradient): the paper's Eq. 21,
    //  Bonet & Lok's conservative form, or the mean of that form and standard SPH's (stabilised).
    enum class Momentum { consistent, conservative, stabilised } momentum = Momentum::consistent;
    bool boundaryContinuity = true;     // boundary particles integrate continuity (false: the boundary model sets rho)
    bool freeSlipWalls = false;         // boundary { wallViscosity freeSlip; }: no viscous force from walls
    double wallBackstop = 0;            // r0 [m]: fluid within r0 of a boundary particle is pushed off it (0: none)
    //- Density diffusion (delta-SPH), not in the paper: msphSchemes densityDiffusion.
    enum class Diffusion { none, molteniColagrossi, fourtakas } densityDiffusion = Diffusion::none;
    double delta = 0.1;
    //- Acoustic damper, not in the paper: msphSchemes acousticDamper { alpha; }, a bulk-viscous
    //  pressure q_a = -alpha rho0 c0 h (div u)_a in the momentum equation (0: off; SphPass.hpp).
    double acousticDamper = 0;
    //- Pair damping, not in the paper: msphSchemes pairDamping { alpha; }, artificial viscosity on the
    //  part of a fluid pair's approach that the resolved (linear) velocity field does not explain
    //  (0: off; SphPass.hpp).
    double pairDamping = 0;
    double minReciprocalCondition = 1e-3;  // below it a moment matrix falls back to Shepard
    //- Uncorrected passes evaluate each pair once for both particles (false: each particle gathers
    //  over all its neighbours, twice the pair work; kept as the reference for tests and benchmarks).
    bool eachPairOnce = true;

    //- h_a; the constant h unless variableH.
    double smoothingLength(double rho_a) const {
        if (!variableH) return h;
        const double r = rho0 / rho_a;
        return h * (dim == 2 ? std::sqrt(r) : std::cbrt(r));
    }
};

}  // namespace msph
