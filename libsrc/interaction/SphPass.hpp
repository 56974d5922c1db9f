// mSPH: the right-hand side of one stage, for one compile-time combination of
// dimension, kernel, viscosity model and kernel correction (on/off).
//
// Gather pass (only when the correction or the SPS stress needs it), for
// fluid a over all b (NUMERICS.md, "Doing it fast"):
//   A_a = sum V_b W p p^T,  N_a = sum V_b W p u_ba^T,  M_a = sum_(b fluid) (m_b/rho_ab) W p u_ba^T
//   C_a = A_a^-1,  grad u_a = [C_a N_a]_{1..d}/h  (plain: sum V_b u_ba (x) grad_a W_ab)
//   U_a = u_a + epsilon M_a^T C_a e0          (XSPH with W^m, Eq. 23)
//   T_a = SPS stress tau_a / rho_a^2 from grad u_a (raw u)
// Fused pass, for every a:
//   continuity (Eq. 8)   d rho_a/dt = sum_b m_b u_ab . G_ab      a fluid and boundary, b all
//   momentum   (Eq. 9)   du_a/dt = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2) G_ab      (consistent)
//                             or -sum_b (V_a V_b/m_a)(P_a G_ab - P_b G_ba)           (conservative)
//                             or the mean of the conservative form and standard SPH's  (stabilised)
//                                -1/2 sum_b (V_a V_b/m_a)[(P_a G_ab - P_b G_ba) + (P_a + P_b) grad_a W_ab]
//                        stabilised: since sum_b V_b G_ab = 0 (self term included), a particle's own
//                        pressure adds nothing to the corrected forms, so nothing holds particles apart
//                        (every arrangement balances a linear pressure). SPH's half adds
//                        -(P_a/rho_a) sum_b V_b grad_a W_ab at uniform pressure: zero on an ordered lattice,
//                        restoring on disorder. Both halves conserve linear and angular momentum.
//                        + viscosity + g                          a fluid, b all
//                        + c0^2 [(r0/r)^4 - (r0/r)^2] x_ab / r^2  a fluid, b boundary within r0 = wallBackstop
//                          (Monaghan 1994, not in the paper: the boundary model's backstop, AdamiBoundary.hpp)
//   XSPH       (Eq. 24)  U_a = u_a + epsilon sum_(b fluid) (m_b/rho_ab) u_ba W_ab (uncorrected methods)
//   time step  (Eq. 30)  sigma_a = max_b |h u_ab . x_ab / (r^2 + eta^2)|
//   density diffusion (delta-SPH, not in the paper; densityDiffusion in msphSchemes), a and b fluid:
//     d rho_a/dt += 2 delta h c0 sum_b V_b [(rho_a - rho_b) - (rho^H_a - rho^H_b)] x_ab . grad_a W_ab / (r^2 + eta^2)
//     = delta h c0 lap(rho - rho^H) with the plain gradient; rho^H_a - rho^H_b = rho0 g . x_ab / c0^2
//     (Fourtakas et al. 2019, linearised: the Tait slope at rho0) or 0 (Molteni & Colagrossi 2009)
//   acoustic damper (not in the paper; acousticDamper { alpha; } in msphSchemes), a fluid, b all:
//     du_a/dt += -sum_b m_b (q_a/rho_a^2 + q_b/rho_b^2) grad_a W_ab      (plain gradient)
//     q_a = -kappa (div u)_a,  (div u)_a = (1/rho_a) sum_b m_b u_ba . grad_a W_ab  (raw u),  kappa = alpha rho0 c0 h
//     q_w = sum_f q_f W_wf / sum_f W_wf   for boundary w (f: fluid), as the adami walls' pressure
//     a bulk viscosity: it acts on compression and expansion only, where sound lives, and leaves a
//     divergence-free flow alone. Without walls its power is exactly -sum_a V_a kappa (div u)_a^2 <= 0;
//     in linear acoustics it damps a wave of number k at alpha c0 h k^2 / 2.
//     Monaghan's artificial viscosity has the bulk part 3 alpha_AV h c0 / 8 (2D; /10 in 3D) of this.
// G_ab is grad_a W^m_ab for fluid a with the correction, grad_a W_ab
// otherwise; u is the smoothed U with the correction (mSPH-T-K), else u.
// Every sum includes the self term b = a (NUMERICS.md).
//
// Without the correction every pair term is antisymmetric (grad_b W_ba =
// -grad_a W_ab, u_ba = -u_ab, h_ab, c_a + c_b and rho_a + rho_b symmetric), so
// each pair is evaluated once, for both particles (eachPairOnce, the default):
//   d rho_a += m_b u_ab . G_ab          d rho_b += m_a u_ab . G_ab
//   du_a/dt += m_b S_ab                  du_b/dt -= m_a S_ab     (S_ab: pressure + viscous term per unit m_b)
//   grad u_a += V_b O_ab                 grad u_b += V_a O_ab    (O_ab = u_ba (x) grad_a W_ab)
// over the neighbour list's owners (NeighbourList::forEachOwner), which no
// two threads share; the corrected passes gather, each particle over its own
// neighbours, writing only its own values. Either way every particle's sums
// are taken in an order fixed by the positions: the same for any thread count.
#pragma once

#include "corrections/MomentMatrix.hpp"
#include "kernels/KernelAt.hpp"
#include "interaction/InteractionPass.hpp"
#include "turbulence/PairTerms.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace msph {

template <int dim, class Kernel, class Viscosity, bool Corrected>
class SphPass final : public InteractionPass<dim> {
public:
    SphPass(const SphSettings<dim>& s, const Dictionary& turbulence) : s_(s), viscosity_(turbulence, s.dx) {}

    void compute(const PassInput<dim>& in, PassOutput<dim>& out, Rates rates = Rates::all) override {
        const std::size_t n = in.particles.size();
        const bool varH = s_.variableH;
        h_.resize(varH ? n : 0);  // with constant h, h and 1/h are the settings' (hOf, invhOf)
        invh_.resize(varH ? n : 0);
        invh0_ = 1 / s_.h;
        pByRho2_.resize(n);
        if constexpr (Corrected) V_.resize(n);
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) {
            const double rho_a = in.particles.rho[a];
            if (varH) {
                h_[a] = s_.smoothingLength(rho_a);
                invh_[a] = 1 / h_[a];
            }
            pByRho2_[a] = in.p[a] / (rho_a * rho_a);
            if constexpr (Corrected) V_[a] = in.particles.m[a] / rho_a;
        }
        if constexpr (Corrected) {
            C_.resize(n);
            corrected_.resize(n);
            Uc_.resize(n);
        } else {
            Uc_.resize(s_.continuityTransport ? n : 0);  // U first, for continuity (xsph { continuity transport; })
        }
        if constexpr (Viscosity::needsStress) T_.resize(n);
        sigma_.resize(n);
        qByRho2_.resize(s_.acousticDamper > 0 ? n : 0);
        S_.resize(s_.pairDamping > 0 ? n : 0);
        if constexpr (!Corrected) xsph_.resize(n);
        const bool momentum = rates == Rates::all;
        if (s_.variableH) run<true>(in, out, momentum);
        else run<false>(in, out, momentum);
    }

    bool usesMomentMatrices() const override { return Corrected; }
    std::size_t bytesPerParticle() const override {
        return (s_.variableH ? 4 : 2) * sizeof(double) +  // (h, 1/h,) p/rho^2, sigma
               (Corrected ? sizeof(SymmetricMoments<dim>) + 1 + sizeof(Vector<dim>) + sizeof(double) : sizeof(Vector<dim>)) +
               (!Corrected && s_.continuityTransport ? sizeof(Vector<dim>) : 0) +
               (Viscosity::needsStress ? sizeof(T_[0]) : 0) + (s_.acousticDamper > 0 ? sizeof(double) : 0) +
               (s_.pairDamping > 0 ? sizeof(SymmetricTensor<dim>) : 0);
    }

private:
    static constexpr bool needsGather = Corrected || Viscosity::needsStress;

    template <bool VarH>
    KernelAt<Kernel, dim> kernelFor(std::size_t a, std::size_t b, const KernelAt<Kernel, dim>& k0) const {
        if constexpr (VarH) return KernelAt<Kernel, dim>(0.5 * (h_[a] + h_[b]));
        else return k0;
    }

    //- h_a and 1/h_a: per particle with variable h, the settings' otherwise (decided at compile time).
    template <bool VarH>
    double hOf(std::size_t a) const {
        if constexpr (VarH) return h_[a];
        else return s_.h;
    }
    template <bool VarH>
    double invhOf(std::size_t a) const {
        if constexpr (VarH) return invh_[a];
        else return invh0_;
    }

    //- eta^2 of the pair's smoothing length: 0.01 h_ab^2 (the settings' value with constant h).
    template <bool VarH>
    double eta2For(const KernelAt<Kernel, dim>& k) const {
        if constexpr (VarH) return 0.01 * k.h * k.h;
        else return s_.eta2;
    }

    //- b, opaque to the optimiser where it is read: GCC must not compile a loop twice, one copy for
    //  each value (loop unswitching), and then round the two copies' shared terms otherwise.
    MSPH_INLINE static bool opaque(bool b) {
        asm("" : "+r"(b));
        return b;
    }

    //- T_a = T, into the symmetric store of the corrected passes or the full one.
    void setStress(std::size_t a, const Tensor<dim>& T) {
        if constexpr (Corrected) T_[a] = SymmetricTensor<dim>::upper(T);
        else T_[a] = T;
    }

    //- T_a = tau_a / rho_a^2 from grad u_a (stress() is tau / rho), and the largest eddy viscosity so far.
    void setStress(std::size_t a, const Tensor<dim>& gradU, double rho_a, double& maxNu_t) {
        setStress(a, Tensor<dim>((1 / rho_a) * viscosity_.stress(gradU)));
        maxNu_t = std::max(maxNu_t, viscosity_.eddyViscosity(gradU));
    }

    //- The pair damping's term per unit m_b for fluid a and b (msphSchemes pairDamping, not in the
    //  paper): du_a/dt += m_b D, du_b/dt -= m_a D, with
    //    D = -Pi_ab grad_a W_ab,  Pi_ab = -alpha (c_a + c_b) h mu / (rho_a + rho_b),  mu = max(w, w~) / (r^2 + eta^2)
    //  where both w = u_ab . x_ab and w~ = w - x_ab . (S_a + S_b) x_ab / 2 are negative, else D = 0.
    //  S is the strain rate (grad u + grad u^T) / 2 of the velocity-gradient gather. A linear velocity
    //  field has u_ab . x_ab = x_ab . S x_ab, so w~ = 0: the term leaves the resolved flow alone and acts
    //  on the approach of a pair that the field does not explain; taking the smaller approach of the
    //  two keeps it dissipative (its power is -m_a m_b Pi_ab w dW/dr / r <= 0). Artificial viscosity's
    //  form (ArtificialViscosity.hpp) on that part; the plain gradient keeps it antisymmetric.
    MSPH_INLINE Vector<dim> pairDampingTerm(std::size_t a, std::size_t b, const Vector<dim>& x_ab, const Vector<dim>& u_ab,
                                            double c_a, double c_b, double invRhoSum, double invR2eta2, double h,
                                            const Vector<dim>& plain) const {
        const double w = u_ab.dot(x_ab);
        if (w >= 0) return Vector<dim>::Zero();
        const double resolved = 0.5 * (S_[a].quadratic(x_ab) + S_[b].quadratic(x_ab));
        const double unresolved = w - resolved;
        if (unresolved >= 0) return Vector<dim>::Zero();
        const double Pi_ab = -s_.pairDamping * (c_a + c_b) * (h * std::max(w, unresolved) * invR2eta2) * invRhoSum;
        return -Pi_ab * plain;
    }

    //- S_a = (grad u_a + grad u_a^T) / 2, for the pair damping.
    void setStrainRate(std::size_t a, const Tensor<dim>& gradU) {
        S_[a] = SymmetricTensor<dim>::upper(Tensor<dim>(0.5 * (gradU + gradU.transpose())));
    }

    //- Every rate, or (momentum false, Rates::continuity) d rho/dt and U alone; each pair twice
    //  (eachPairOnce false) always gives every rate.
    template <bool VarH>
    void run(const PassInput<dim>& in, PassOutput<dim>& out, bool momentum) {
        out.limits.maxViscosity = viscosity_.nu();
        out.fallbacks = 0;
        const bool diffusion = s_.densityDiffusion != SphSettings<dim>::Diffusion::none;
        if constexpr (!Corrected)
            if (s_.continuityTransport) transportVelocity<VarH>(in);
        if (s_.eachPairOnce) {
            if constexpr (Corrected) gather<VarH>(in, out, momentum);  // each particle's own C_a first
            else if constexpr (needsGather)
                if (momentum) gatherOnce<VarH>(in, out);  // the SPS stress: momentum only
            if (momentum && s_.acousticDamper > 0) dampingPressure<VarH>(in, out);
            // compiled apart with continuity on U (xsph { continuity transport; }): a branch per pair
            // there made the default 3D SPH step 4% slower
            if constexpr (!Corrected)
                if (s_.continuityTransport) {
                    fusedOnceFor<VarH, true>(in, out, momentum, diffusion);
                    return;
                }
            fusedOnceFor<VarH, false>(in, out, momentum, diffusion);
            return;
        }
        if constexpr (needsGather) gather<VarH>(in, out, true);
        if (s_.acousticDamper > 0) dampingPressure<VarH>(in, out);
        if (diffusion) fused<VarH, true>(in, out);
        else fused<VarH, false>(in, out);
    }

    //- fusedOnce compiled for the case's density diffusion and pair damping. The damping is compiled
    //  apart too (a branch per pair made 2D mSPH-T-K's step 3% slower against SPH's, in turn: 2.04x
    //  against 1.99x over seven rounds), and only where a velocity gradient exists (InteractionPass::New).
    template <bool VarH, bool Transport>
    void fusedOnceFor(const PassInput<dim>& in, PassOutput<dim>& out, bool momentum, bool diffusion) {
        if constexpr (Corrected || Viscosity::needsStress)
            if (s_.pairDamping > 0) {
                if (diffusion) fusedOnce<VarH, true, Transport, true>(in, out, momentum);
                else fusedOnce<VarH, false, Transport, true>(in, out, momentum);
                return;
            }
        if (diffusion) fusedOnce<VarH, true, Transport, false>(in, out, momentum);
        else fusedOnce<VarH, false, Transport, false>(in, out, momentum);
    }

    //- U_a = u_a + epsilon sum_b (m_b / rho_ab) u_ba W_ab over fluid b (XSPH, Eq. 23), every fluid a over
    //  all its neighbours, before the pair loop: with xsph { continuity transport; } continuity takes
    //  U_ab, the relative velocity the particles move with (uncorrected passes; the corrected ones
    //  form U in their gather).
    template <bool VarH>
    void transportVelocity(const PassInput<dim>& in) {
        const auto& P = in.particles;
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k0(s_.h);
        const double epsilon = s_.xsphEpsilon, norm0 = k0.norm, invh0 = k0.invh;
        const double* X = P.x.data()->data();
        const double* U = P.u.data()->data();
        const double* m = P.m.data();
        const double* rho = P.rho.data();
#pragma omp parallel
        {
            // one particle's neighbours, and 1 for a fluid one (a byte array does not vectorise)
            std::vector<std::uint32_t> listed;
            std::vector<double> fluidB;
#pragma omp for schedule(static)
            for (std::size_t a = 0; a < n; ++a) {
                const Vector<dim> u_a = P.u[a];
                if (P.type[a] != fluid) {
                    Uc_[a] = u_a;
                    continue;
                }
                const std::size_t count = listNeighbours(in, a, 0, listed, fluidB);
                // vectorised over the neighbours: W beyond the support is 0 (the kernels are written
                // with (.)_+), and a itself adds u_aa = 0, so neither needs a test
                const std::uint32_t* __restrict idx = listed.data();
                const double* __restrict isFluid = fluidB.data();
                const double rho_a = rho[a];
                const double x0 = X[dim * a], x1 = X[dim * a + 1], x2 = dim == 3 ? X[dim * a + dim - 1] : 0;
                const double v0 = U[dim * a], v1 = U[dim * a + 1], v2 = dim == 3 ? U[dim * a + dim - 1] : 0;
                double s0 = 0, s1 = 0, s2 = 0;  // scalars: GCC does not vectorise an array reduction here
#pragma omp simd reduction(+ : s0, s1, s2)
                for (std::size_t k = 0; k < count; ++k) {
                    const std::size_t b = idx[k];
                    double r2 = (x0 - X[dim * b]) * (x0 - X[dim * b]) + (x1 - X[dim * b + 1]) * (x1 - X[dim * b + 1]);
                    if constexpr (dim == 3) r2 += (x2 - X[dim * b + 2]) * (x2 - X[dim * b + 2]);
                    double W;
                    if constexpr (VarH) {
                        const KernelAt<Kernel, dim> kk(0.5 * (h_[a] + h_[b]));
                        W = kk.W(std::sqrt(r2) * kk.invh);
                    } else {
                        W = norm0 * Kernel::f(std::sqrt(r2) * invh0);
                    }
                    const double c = isFluid[k] * 2 * m[b] / (rho_a + rho[b]) * W;
                    s0 += c * (U[dim * b] - v0);
                    s1 += c * (U[dim * b + 1] - v1);
                    if constexpr (dim == 3) s2 += c * (U[dim * b + 2] - v2);
                }
                Vector<dim> xsph;
                xsph[0] = s0;
                xsph[1] = s1;
                if constexpr (dim == 3) xsph[dim - 1] = s2;
                Uc_[a] = u_a + epsilon * xsph;
            }
        }
    }

    //- a's listed neighbours into `listed` and 1 for each fluid one into `fluidB` (a byte array does not
    //  vectorise), both with room for `spare` entries more; returns how many were listed.
    static std::size_t listNeighbours(const PassInput<dim>& in, std::size_t a, std::size_t spare,
                                      std::vector<std::uint32_t>& listed, std::vector<double>& fluidB) {
        const std::size_t room = in.neighbours.maxListed(a) + spare;
        if (listed.size() < room) {
            listed.resize(room);
            fluidB.resize(room);
        }
        std::size_t count = 0;
        in.neighbours.forEach(a, [&](std::size_t b) MSPH_INLINE {
            listed[count] = static_cast<std::uint32_t>(b);
            fluidB[count++] = in.particles.type[b] == fluid;
        });
        return count;
    }

    //- The plain velocity gradient and the SPS stress, each pair once (uncorrected passes).
    template <bool VarH>
    void gatherOnce(const PassInput<dim>& in, PassOutput<dim>& out) {
        const auto& P = in.particles;
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k0(s_.h);
        const bool damping = s_.pairDamping > 0;
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) T_[a].setZero();  // grad u first, then the stress
        in.neighbours.forEachOwner([&](std::size_t a) MSPH_INLINE {
            const bool fluidA = P.type[a] == fluid;
            const Vector<dim> x_a = P.x[a], u_a = P.u[a];
            const double V_a = P.m[a] / P.rho[a];
            Tensor<dim> gradU = Tensor<dim>::Zero();
            in.neighbours.forEachUpper(a, [&](std::size_t b) MSPH_INLINE {
                const Vector<dim> x_ab = x_a - P.x[b];
                const double r2 = x_ab.squaredNorm();
                const auto k = kernelFor<VarH>(a, b, k0);
                if (r2 >= k.support2 || r2 == 0) return;
                const double r = std::sqrt(r2);
                const Tensor<dim> O = (k.dWdr(r * k.invh) / r) * (P.u[b] - u_a) * x_ab.transpose();
                if (fluidA) gradU.noalias() += (P.m[b] / P.rho[b]) * O;
                if (P.type[b] == fluid) T_[b].noalias() += V_a * O;
            });
            if (fluidA) T_[a] += gradU;
        });
        double maxNu_t = 0;
#pragma omp parallel for schedule(static) reduction(max : maxNu_t)
        for (std::size_t a = 0; a < n; ++a) {
            if (P.type[a] != fluid) continue;
            if (damping) setStrainRate(a, T_[a]);
            setStress(a, Tensor<dim>(T_[a]), P.rho[a], maxNu_t);
        }
        out.limits.maxViscosity = viscosity_.nu() + maxNu_t;
    }

    //- The acoustic damper's q_a / rho_a^2 for fluid a (0 for boundaries), each pair once: the
    //  continuity sum S_a = sum_b m_b u_ab . grad_a W_ab with the plain gradient and the raw u
    //  (u_ba . grad_b W_ba = u_ab . grad_a W_ab serves b), then q_a = -kappa (div u)_a = kappa S_a / rho_a.
    template <bool VarH>
    void dampingPressure(const PassInput<dim>& in, PassOutput<dim>& out) {
        const auto& P = in.particles;
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k0(s_.h);
        const double kappa = s_.acousticDamper * s_.rho0 * s_.eos.c0 * s_.h;
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) qByRho2_[a] = 0;
        in.neighbours.forEachOwner([&](std::size_t a) MSPH_INLINE {
            const bool fluidA = P.type[a] == fluid;
            const Vector<dim> x_a = P.x[a], u_a = P.u[a];
            const double m_a = P.m[a];
            double sum = 0;
            in.neighbours.forEachUpper(a, [&](std::size_t b) MSPH_INLINE {
                const bool fluidB = P.type[b] == fluid;
                if (!fluidA && !fluidB) return;
                const Vector<dim> x_ab = x_a - P.x[b];
                const double r2 = x_ab.squaredNorm();
                const auto k = kernelFor<VarH>(a, b, k0);
                if (r2 >= k.support2 || r2 == 0) return;
                const double r = std::sqrt(r2);
                const double uG = (k.dWdr(r * k.invh) / r) * (u_a - P.u[b]).dot(x_ab);
                sum += P.m[b] * uG;
                if (fluidB) qByRho2_[b] += m_a * uG;
            });
            if (fluidA) qByRho2_[a] += sum;
        });
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) {
            const double rho_a = P.rho[a];
            qByRho2_[a] = P.type[a] == fluid ? kappa * qByRho2_[a] / (rho_a * rho_a * rho_a) : 0;
        }
        // boundary particles carry the fluid's q, Shepard-interpolated (as the adami walls carry its p):
        // with q = 0 there, the fluid next to a wall is pushed off it or onto it at every compression
        // and expansion, and a wave in a closed box took energy from the walls (AcousticDamper.*)
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) {
            if (P.type[a] == fluid) continue;
            const Vector<dim> x_a = P.x[a];
            double sumW = 0, sumQ = 0;
            in.neighbours.forEach(a, [&](std::size_t b) MSPH_INLINE {
                if (P.type[b] != fluid) return;
                const double r2 = (x_a - P.x[b]).squaredNorm();
                const auto k = kernelFor<VarH>(a, b, k0);
                if (r2 >= k.support2) return;
                const double W = k.W(std::sqrt(r2) * k.invh);
                sumW += W;
                sumQ += W * qByRho2_[b] * (P.rho[b] * P.rho[b]);
            });
            qByRho2_[a] = sumW > 0 ? sumQ / (sumW * P.rho[a] * P.rho[a]) : 0;
        }
        out.limits.maxViscosity += s_.acousticDamper * s_.eos.c0 * s_.h;  // kappa / rho0 in the viscous bound
    }

    //- What the fused passes read of the settings, once per pass.
    struct FusedConstants {
        double epsilon;
        bool conservative, blended, boundaryContinuity, freeSlip;
        double backstop2, c02;  // wall backstop r0^2 and c0^2
        // density diffusion: 2 delta c0 (times h_ab), and the hydrostatic slope rho0 g / c0^2 (Fourtakas) or 0
        double diffusion;
        Vector<dim> hydrostatic;
        explicit FusedConstants(const SphSettings<dim>& s)
            : epsilon(s.xsphEpsilon),
              conservative(s.momentum != SphSettings<dim>::Momentum::consistent),
              blended(Corrected && s.momentum == SphSettings<dim>::Momentum::stabilised),
              boundaryContinuity(s.boundaryContinuity), freeSlip(s.freeSlipWalls),
              backstop2(s.wallBackstop * s.wallBackstop), c02(s.eos.c0 * s.eos.c0), diffusion(2 * s.delta * s.eos.c0),
              hydrostatic(s.densityDiffusion == SphSettings<dim>::Diffusion::fourtakas
                              ? Vector<dim>(s.rho0 * s.g / (s.eos.c0 * s.eos.c0))
                              : Vector<dim>::Zero()) {}
    };

    //- Continuity, momentum, XSPH and the time-step bound, each pair once: the same terms as fused().
    //  Without the correction one evaluation of the pair term S_ab serves both particles; with it
    //  G_ab (C_a) and G_ba (C_b) are both formed once, and the viscous term, not antisymmetric with
    //  corrected gradients, is evaluated for each side. The corrected self term b = a is the owner's.
    //  With continuity alone (Rates::continuity) each pair stops after its continuity terms (and
    //  XSPH's). That is a branch at run time, the same compiled code for both: compiled apart,
    //  GCC fused and vectorised the continuity terms otherwise where momentum did not share their
    //  values (floating-point contraction), 1-4 ulp apart; this way they are bitwise the same.
    template <bool VarH, bool Diffusion, bool Transport, bool Damping>
    void fusedOnce(const PassInput<dim>& in, PassOutput<dim>& out, bool momentum) {
        const auto& P = in.particles;
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k0(s_.h);
        const FusedConstants f(s_);
        const auto& [epsilon, conservative, blended, boundaryContinuity, freeSlip, backstop2, c02, diffusion,
                     hydrostatic] = f;
        const bool damper = s_.acousticDamper > 0;
        // Transport: continuity takes U (Uc_), uncorrected passes only
        static_assert(!(Corrected && Transport), "the corrected passes take U already");
        const auto momentumHere = [momentum]() MSPH_INLINE { return opaque(momentum); };
        static const Tensor<dim> zero = Tensor<dim>::Zero();
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) {
            out.drhodt[a] = 0;
            out.dudt[a].setZero();
            sigma_[a] = 0;
            if constexpr (!Corrected) xsph_[a].setZero();
        }
        in.neighbours.forEachOwner([&](std::size_t a) MSPH_INLINE {
            // a receives continuity (and sigma) if fluid or where boundaries integrate it, momentum if fluid
            const bool fluidA = P.type[a] == fluid, ratesA = fluidA || boundaryContinuity;
            const Vector<dim> x_a = P.x[a], u_a = velocity(P, a);
            [[maybe_unused]] Vector<dim> U_a;
            if constexpr (Transport) U_a = Uc_[a];
            const double m_a = P.m[a], rho_a = P.rho[a], c_a = in.c[a], p_a = in.p[a], Prho_a = pByRho2_[a];
            const double Q_a = damper ? qByRho2_[a] : 0;
            double drho = 0, sigma = 0;
            Vector<dim> acc = Vector<dim>::Zero(), xsph = Vector<dim>::Zero();
            // the owner's C_a and T_a held here: read through the arrays, they were read again at
            // every pair (the stores to b's rates might alias them, for all the compiler knows)
            const Tensor<dim> T_a = stressOf(a);
            Tensor<dim> T_ab = zero;  // T_a + T_b, formed once per pair for both sides
            [[maybe_unused]] SymmetricMoments<dim> C_a;
            [[maybe_unused]] bool correctedA = false;
            if constexpr (Corrected) {
                correctedA = fluidA && corrected_[a];
                if (correctedA) C_a = C_[a];
                // the self term: u_aa = 0 and the conservative forms cancel; the consistent pressure
                // and the SPS stress remain
                if (momentum && correctedA) {
                    const auto k = kernelFor<VarH>(a, a, k0);
                    const Vector<dim> G_aa = (k.W(0) * invhOf<VarH>(a)) * C_a.timesTail(Vector<dim>::Zero());  // y = 0
                    if (!conservative) acc -= m_a * (2 * Prho_a) * G_aa;
                    if constexpr (Viscosity::needsStress) T_ab = 2 * T_a;
                    acc += viscosity_.acceleration(PairTerms<dim>{m_a, c_a, c_a, 1 / (2 * rho_a),
                                                                  1 / eta2For<VarH>(k), k.h,
                                                                  Vector<dim>::Zero(), Vector<dim>::Zero(), G_aa,
                                                                  &T_ab});
                }
            }
            in.neighbours.forEachUpper(a, [&](std::size_t b) MSPH_INLINE {
                const Vector<dim> x_ab = x_a - P.x[b];
                const double r2 = x_ab.squaredNorm();
                const auto k = kernelFor<VarH>(a, b, k0);
                if (r2 >= k.support2) return;
                const bool fluidB = P.type[b] == fluid, ratesB = fluidB || boundaryContinuity;
                const double r = std::sqrt(r2), q = r * k.invh, dWdr = k.dWdr(q);
                const Vector<dim> plain = r2 > 0 ? Vector<dim>(x_ab * (dWdr / r)) : Vector<dim>::Zero();
                const Vector<dim> u_ab = u_a - velocity(P, b);
                const double m_b = P.m[b], rho_b = P.rho[b], p_b = in.p[b];
                const double invR2eta2 = 1 / (r2 + eta2For<VarH>(k));
                // the time-step term, for the limits: with the correction its maxima are taken after the
                // momentum check, so that a continuity-only evaluation skips them (with the stress skips,
                // 3D mSPH-T-K's step 8% faster: doc/speed.md); without it here, since after the check
                // standard SPH's 3D step measured no faster. s itself is formed here either way: formed
                // after the check, it rounded otherwise in the predictor-corrector's corrected passes.
                const double s = std::abs(k.h * u_ab.dot(x_ab) * invR2eta2);
                const auto timeStepTerm = [&]() MSPH_INLINE {
                    if (ratesA) sigma = std::max(sigma, s);
                    if (ratesB) sigma_[b] = std::max(sigma_[b], s);
                };
                if constexpr (!Corrected) timeStepTerm();
                if constexpr (Diffusion)
                    if (fluidA && fluidB && r2 > 0) {  // x_ab . grad_a W_ab = r dW/dr
                        const double d = diffusion * k.h * ((rho_a - rho_b) - hydrostatic.dot(x_ab)) * r * dWdr * invR2eta2;
                        drho += (m_b / rho_b) * d;
                        out.drhodt[b] -= (m_a / rho_a) * d;
                    }
                const double invRhoSum = 1 / (rho_a + rho_b);
                const bool viscous = !freeSlip || (fluidA && fluidB);  // free-slip walls exert no viscous force
                // T_a + T_b, for momentum only (a continuity-only evaluation forms no stress)
                const auto stressSum = [&]() MSPH_INLINE {
                    if constexpr (Viscosity::needsStress)
                        if (viscous) assignSum(T_ab, T_a, T_[b]);
                };
                if constexpr (Corrected) {
                    const double W = k.W(q);
                    const Vector<dim> G_ab = correctedA ? correctedGradient(C_a, invhOf<VarH>(a), x_ab, W) : plain;
                    const Vector<dim> G_ba = fluidB ? gradient<VarH>(b, -x_ab, W, [&] { return Vector<dim>(-plain); })
                                                    : Vector<dim>(-plain);
                    if (ratesA) drho += m_b * u_ab.dot(G_ab);
                    if (ratesB) out.drhodt[b] -= m_a * u_ab.dot(G_ba);
                    if (!momentumHere()) return;
                    timeStepTerm();
                    stressSum();
                    if (conservative) {  // F_ab = V_a V_b D: du_a -= F / m_a = (m_b / (rho_a rho_b)) D, du_b += F / m_b
                        const Vector<dim> D = blended ? Vector<dim>(0.5 * ((p_a * G_ab - p_b * G_ba) + (p_a + p_b) * plain))
                                                      : Vector<dim>(p_a * G_ab - p_b * G_ba);
                        const double invRhoRho = 1 / (rho_a * rho_b);
                        if (fluidA) addScaled(acc, -m_b * invRhoRho, D);
                        if (fluidB) addScaled(out.dudt[b], m_a * invRhoRho, D);
                    } else {
                        const double pressure = Prho_a + pByRho2_[b];
                        if (fluidA) addScaled(acc, -m_b * pressure, G_ab);
                        if (fluidB) addScaled(out.dudt[b], -m_a * pressure, G_ba);
                    }
                    if (damper) {  // the acoustic damper, plain gradient: antisymmetric
                        const double Q = Q_a + qByRho2_[b];
                        if (fluidA) addScaled(acc, -m_b * Q, plain);
                        if (fluidB) addScaled(out.dudt[b], m_a * Q, plain);
                    }
                    if (viscous) {
                        if (fluidA)
                            acc += viscosity_.acceleration(
                                PairTerms<dim>{m_b, c_a, in.c[b], invRhoSum, invR2eta2, k.h, x_ab, u_ab, G_ab, &T_ab});
                        if (fluidB)
                            out.dudt[b] += viscosity_.acceleration(PairTerms<dim>{
                                m_a, in.c[b], c_a, invRhoSum, invR2eta2, k.h, -x_ab, -u_ab, G_ba, &T_ab});
                    }
                    if (Damping && fluidA && fluidB) {
                        const Vector<dim> D = pairDampingTerm(a, b, x_ab, u_ab, c_a, in.c[b], invRhoSum, invR2eta2, k.h, plain);
                        addScaled(acc, m_b, D);
                        addScaled(out.dudt[b], -m_a, D);
                    }
                } else {
                    double uG;
                    if constexpr (Transport) uG = (U_a - Uc_[b]).dot(plain);
                    else uG = u_ab.dot(plain);
                    if (ratesA) drho += m_b * uG;
                    if (ratesB) out.drhodt[b] += m_a * uG;
                    if (momentumHere()) {
                        stressSum();
                        // -(V_a V_b / m_a)(p_a + p_b) G_ab per unit m_b, or the paper's form
                        const double pressure = (conservative ? (p_a + p_b) / (rho_a * rho_b) : Prho_a + pByRho2_[b]) +
                                                (damper ? Q_a + qByRho2_[b] : 0);  // + the acoustic damper
                        Vector<dim> S = -pressure * plain;
                        if (viscous)
                            S += viscosity_.acceleration(
                                PairTerms<dim>{1.0, c_a, in.c[b], invRhoSum, invR2eta2, k.h, x_ab, u_ab, plain, &T_ab});
                        if (Damping && fluidA && fluidB)
                            S += pairDampingTerm(a, b, x_ab, u_ab, c_a, in.c[b], invRhoSum, invR2eta2, k.h, plain);
                        if (fluidA) addScaled(acc, m_b, S);
                        if (fluidB) addScaled(out.dudt[b], -m_a, S);
                    }
                    if (!Transport && fluidA && fluidB) {  // m_b / rho_ab with rho_ab = (rho_a + rho_b) / 2
                        const Vector<dim> X = (2 * invRhoSum * k.W(q)) * u_ab;
                        addScaled(xsph, -m_b, X);
                        addScaled(xsph_[b], m_a, X);
                    }
                }
                if (backstop2 > 0 && fluidA != fluidB && r2 < backstop2 && r2 > 0 && momentumHere()) {
                    const double q2 = backstop2 / r2;  // (r0/r)^2; pushes the fluid particle off the wall one
                    const Vector<dim> push = (c02 * (q2 * q2 - q2) / r2) * x_ab;
                    if (fluidA) acc += push;
                    else out.dudt[b] -= push;
                }
            });
            if (ratesA) {
                out.drhodt[a] += drho;
                sigma_[a] = std::max(sigma_[a], sigma);
            }
            if (fluidA) {
                out.dudt[a] += acc;
                if constexpr (!Corrected) xsph_[a] += xsph;
            }
        });
        // the transport velocity of fluid a: the smoothed U with the correction, else u + XSPH
        const auto transport = [&](std::size_t a) -> Vector<dim> {
            if constexpr (Corrected || Transport) return Uc_[a];
            else return P.u[a] + epsilon * xsph_[a];
        };
        if (!momentum) {
#pragma omp parallel for schedule(static)
            for (std::size_t a = 0; a < n; ++a) out.U[a] = P.type[a] == fluid ? transport(a) : P.u[a];
            return;
        }
        double dtCFL = 1e300, maxForce = 0;
#pragma omp parallel for schedule(static) reduction(min : dtCFL) reduction(max : maxForce)
        for (std::size_t a = 0; a < n; ++a) {
            const bool fluidA = P.type[a] == fluid;
            if (fluidA || boundaryContinuity) dtCFL = std::min(dtCFL, hOf<VarH>(a) / (in.c[a] + sigma_[a]));
            if (fluidA) {
                out.dudt[a] += s_.g;
                out.U[a] = transport(a);
                maxForce = std::max(maxForce, out.dudt[a].norm());
            } else {
                out.U[a] = P.u[a];
            }
        }
        out.limits.dtCFL = dtCFL;
        out.limits.maxForce = maxForce;
    }

    //- C_a, the corrected U_a and (with stress true, for momentum) the SPS stress of every fluid a,
    //  each particle over all its neighbours.
    template <bool VarH>
    void gather(const PassInput<dim>& in, PassOutput<dim>& out, bool stress) {
        const auto& P = in.particles;
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k0(s_.h);
        long fallbacks = 0;
        double maxNu_t = 0;
        const bool damping = s_.pairDamping > 0;
#pragma omp parallel reduction(+ : fallbacks) reduction(max : maxNu_t)
        {
            // one particle's neighbours and their sums, per thread (Corrected only)
            std::vector<std::uint32_t> listed;
            std::vector<double> fluidB;  // 1 for a fluid neighbour (a byte array does not vectorise)
            NeighbourhoodSums<dim> hood;
            const auto [begin, end] = in.neighbours.threadFluidShare(n);
            for (std::size_t a = begin; a < end; ++a) {
                if (P.type[a] != fluid) {
                    if constexpr (Viscosity::needsStress) setStress(a, Tensor<dim>::Zero());
                    if constexpr (Corrected) {
                        corrected_[a] = 0;
                        Uc_[a] = P.u[a];
                    }
                    continue;
                }
                const Vector<dim> x_a = P.x[a], u_a = P.u[a];
                const double rho_a = P.rho[a], invh_a = invhOf<VarH>(a);
                Tensor<dim> gradU = Tensor<dim>::Zero();

                // grad u_a = sum V_b u_ba (x) grad_a W_ab with the plain gradient
                // (without the correction, or where it falls back).
                auto plainVelocityGradient = [&] {
                    in.neighbours.forEach(a, [&](std::size_t b) MSPH_INLINE {
                        const Vector<dim> x_ab = x_a - P.x[b];
                        const double r2 = x_ab.squaredNorm();
                        const auto k = kernelFor<VarH>(a, b, k0);
                        if (r2 >= k.support2 || b == a) return;
                        const double r = std::sqrt(r2);
                        gradU.noalias() += (P.m[b] / P.rho[b] * k.dWdr(r * k.invh) / r) * (P.u[b] - u_a) * x_ab.transpose();
                    });
                };

                if constexpr (Corrected) {
                    // room for a block more, so that the padding below needs no checks
                    const std::size_t lanes = NeighbourhoodSums<dim>::lanes;
                    const std::size_t count = listNeighbours(in, a, lanes, listed, fluidB);
                    hood.resize(count);
                    // whole blocks: the last one's spare lanes evaluate a itself and pad() then zeroes
                    // them, so that the loop has no scalar remainder (2D lists are about 25 long)
                    const std::size_t padded = (count + lanes - 1) / lanes * lanes;
                    std::fill(listed.begin() + count, listed.begin() + padded, static_cast<std::uint32_t>(a));
                    std::fill(fluidB.begin() + count, fluidB.begin() + padded, 0.0);
                    // per neighbour, vectorised over them: W beyond the support is 0 (the kernels
                    // are written with (.)_+), so the skin's candidates need no test
                    double* __restrict w = hood.w();
                    double* __restrict wm = hood.wm();
                    double* __restrict y[dim];
                    double* __restrict du[dim];
                    for (int d = 0; d < dim; ++d) {
                        y[d] = hood.y(d);
                        du[d] = hood.u(d);
                    }
                    const std::uint32_t* __restrict idx = listed.data();
                    const double* X = P.x.data()->data();
                    const double* U = P.u.data()->data();
                    const double* m = P.m.data();
                    const double* rho = P.rho.data();
                    const double* V = V_.data();
                    const double* isFluid = fluidB.data();
                    const double norm0 = k0.norm, invh0 = k0.invh;
#pragma omp simd
                    for (std::size_t k = 0; k < padded; ++k) {
                        const std::size_t b = idx[k];
                        double r2 = 0;
                        for (int d = 0; d < dim; ++d) {
                            const double x_ab = x_a[d] - X[dim * b + d];
                            r2 += x_ab * x_ab;
                            y[d][k] = -x_ab * invh_a;
                            du[d][k] = U[dim * b + d] - u_a[d];
                        }
                        double W;  // k0 is read as two numbers: a copy of it per lane does not vectorise
                        if constexpr (VarH) {
                            const KernelAt<Kernel, dim> kk(0.5 * (h_[a] + h_[b]));
                            W = kk.W(std::sqrt(r2) * kk.invh);
                        } else {
                            W = norm0 * Kernel::f(std::sqrt(r2) * invh0);
                        }
                        w[k] = V[b] * W;
                        wm[k] = isFluid[k] * (m[b] / (0.5 * (rho_a + rho[b])) * W);
                    }
                    hood.pad();
                    const bool ok = invertMoments<dim>(hood.moments(), C_[a], s_.minReciprocalCondition);
                    corrected_[a] = ok;
                    fallbacks += !ok;
                    Uc_[a] = u_a + s_.xsphEpsilon * (hood.flux(true).transpose() * C_[a].col0());
                    // continuity alone needs no velocity gradient; without SPS only the pair damping does
                    if (!opaque(stress) || !(Viscosity::needsStress || damping)) continue;
                    if (ok) gradU = (C_[a].full() * hood.flux(false)).template bottomRows<dim>().transpose() * invh_a;
                    else plainVelocityGradient();
                } else {
                    plainVelocityGradient();
                }
                if constexpr (Viscosity::needsStress) setStress(a, gradU, rho_a, maxNu_t);
                if (damping) setStrainRate(a, gradU);
            }
        }
        out.fallbacks = fallbacks;
        out.limits.maxViscosity = viscosity_.nu() + maxNu_t;
    }

    //- The corrected G_ab = W (C_a p_ab)_{1..d} / h_a from C_a (the owner's, held by the caller, or C_[a]).
    MSPH_INLINE static Vector<dim> correctedGradient(const SymmetricMoments<dim>& C_a, double invh_a, const Vector<dim>& x_ab, double W) {
        return (W * invh_a) * C_a.timesTail(Vector<dim>(-x_ab * invh_a));
    }

    //- G_ab for particle a: corrected, or plain() where a has no correction.
    template <bool VarH, class Plain>
    Vector<dim> gradient(std::size_t a, const Vector<dim>& x_ab, double W, const Plain& plain) const {
        if constexpr (Corrected)
            if (corrected_[a]) return correctedGradient(C_[a], invhOf<VarH>(a), x_ab, W);
        return plain();
    }

    template <bool VarH, bool Diffusion>
    void fused(const PassInput<dim>& in, PassOutput<dim>& out) {
        const auto& P = in.particles;
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k0(s_.h);
        const FusedConstants f(s_);
        const auto& [epsilon, conservative, blended, boundaryContinuity, freeSlip, backstop2, c02, diffusion,
                     hydrostatic] = f;
        const bool damper = s_.acousticDamper > 0, damping = s_.pairDamping > 0;
        const bool transportC = !Corrected && s_.continuityTransport;  // continuity takes U (Uc_)
        static const Tensor<dim> zero = Tensor<dim>::Zero();
        double dtCFL = 1e300, maxForce = 0;

#pragma omp parallel for schedule(static) reduction(min : dtCFL) reduction(max : maxForce)
        for (std::size_t a = 0; a < n; ++a) {
            const bool fluidA = P.type[a] == fluid;
            if (!fluidA && !boundaryContinuity) {  // the boundary model sets its density
                out.drhodt[a] = 0;
                out.dudt[a].setZero();
                out.U[a] = P.u[a];
                continue;
            }
            const Vector<dim>& x_a = P.x[a];
            const Vector<dim> u_a = velocity(P, a);
            const Vector<dim> U_a = transportC ? Uc_[a] : u_a;
            const double rho_a = P.rho[a], c_a = in.c[a], p_a = in.p[a], V_a = P.m[a] / rho_a;
            const double Prho_a = pByRho2_[a];
            const Tensor<dim> T_a = stressOf(a);  // once per particle, not per pair
            double drho = 0, sigma = 0;
            Vector<dim> acc = Vector<dim>::Zero(), xsph = Vector<dim>::Zero();

            in.neighbours.forEach(a, [&](std::size_t b) MSPH_INLINE {
                // Fixed boundary particles only integrate continuity, and
                // boundary-boundary pairs have u_ab = 0. The self term b = a
                // vanishes with the plain gradient but not with the corrected
                // one (G_aa != 0 where the neighbourhood is lopsided): without
                // it a linear pressure field is not differentiated exactly.
                if ((b == a && !(Corrected && fluidA)) || (!fluidA && P.type[b] != fluid)) return;
                const Vector<dim> x_ab = x_a - P.x[b];
                const double r2 = x_ab.squaredNorm();
                const auto k = kernelFor<VarH>(a, b, k0);
                if (r2 >= k.support2) return;
                const double r = std::sqrt(r2), q = r * k.invh;
                const double W = k.W(q);
                // grad_a W_ab, evaluated where a plain gradient is used; recomputed
                // rather than cached (a cached copy measured slower: one 3D mSPH-T-K
                // pass 59 ms against 44-46 ms, 2D within the noise)
                auto plain = [&]() -> Vector<dim> {
                    return r2 > 0 ? Vector<dim>(x_ab * (k.dWdr(q) / r)) : Vector<dim>::Zero();
                };
                const Vector<dim> G_ab = fluidA ? gradient<VarH>(a, x_ab, W, plain) : plain();
                const Vector<dim> u_ab = u_a - velocity(P, b);
                const double m_b = P.m[b], rho_b = P.rho[b];
                const double invR2eta2 = 1 / (r2 + eta2For<VarH>(k));
                if (transportC) drho += m_b * (U_a - Uc_[b]).dot(G_ab);
                else drho += m_b * u_ab.dot(G_ab);
                sigma = std::max(sigma, std::abs(k.h * u_ab.dot(x_ab) * invR2eta2));
                if (!fluidA) return;
                if constexpr (Diffusion)
                    if (P.type[b] == fluid && r2 > 0)  // x_ab . grad_a W_ab = r dW/dr
                        drho += diffusion * k.h * (m_b / rho_b) * ((rho_a - rho_b) - hydrostatic.dot(x_ab)) *
                                r * k.dWdr(q) * invR2eta2;

                if (conservative) {
                    auto minusPlain = [&]() -> Vector<dim> { return -plain(); };
                    const Vector<dim> G_ba = P.type[b] == fluid ? gradient<VarH>(b, -x_ab, W, minusPlain) : minusPlain();
                    const double VV = V_a * m_b / rho_b / P.m[a], p_b = in.p[b];
                    if (blended) acc -= (0.5 * VV) * ((p_a * G_ab - p_b * G_ba) + (p_a + p_b) * plain());
                    else acc -= VV * (p_a * G_ab - p_b * G_ba);
                } else {
                    acc -= m_b * (Prho_a + pByRho2_[b]) * G_ab;
                }
                if (damper) acc -= m_b * (qByRho2_[a] + qByRho2_[b]) * plain();
                if (backstop2 > 0 && P.type[b] != fluid && r2 < backstop2 && r2 > 0) {
                    const double q2 = backstop2 / r2;  // (r0/r)^2
                    acc += (c02 * (q2 * q2 - q2) / r2) * x_ab;
                }
                if (freeSlip && P.type[b] != fluid) return;  // walls exert no viscous force
                Tensor<dim> T_ab = zero;
                if constexpr (Viscosity::needsStress) assignSum(T_ab, T_a, T_[b]);
                const double invRhoSum = 1 / (rho_a + rho_b);
                acc += viscosity_.acceleration(
                    PairTerms<dim>{m_b, c_a, in.c[b], invRhoSum, invR2eta2, k.h, x_ab, u_ab, G_ab, &T_ab});
                if (damping && P.type[b] == fluid)
                    acc += m_b * pairDampingTerm(a, b, x_ab, u_ab, c_a, in.c[b], invRhoSum, invR2eta2, k.h, plain());
                if constexpr (!Corrected)  // m_b / rho_ab with rho_ab = (rho_a + rho_b) / 2
                    if (P.type[b] == fluid && !transportC) xsph -= (2 * m_b * invRhoSum * W) * (P.u[a] - P.u[b]);
            });

            out.drhodt[a] = drho;
            dtCFL = std::min(dtCFL, hOf<VarH>(a) / (c_a + sigma));
            if (fluidA) {
                acc += s_.g;
                out.dudt[a] = acc;
                if constexpr (Corrected) out.U[a] = Uc_[a];
                else out.U[a] = transportC ? Uc_[a] : Vector<dim>(P.u[a] + epsilon * xsph);
                maxForce = std::max(maxForce, acc.norm());
            } else {
                out.dudt[a].setZero();
                out.U[a] = P.u[a];
            }
        }
        out.limits.dtCFL = dtCFL;
        out.limits.maxForce = maxForce;
    }

    //- T_a, the SPS stress tau_a / rho_a^2 (zero for models without it).
    Tensor<dim> stressOf(std::size_t a) const {
        if constexpr (!Viscosity::needsStress) return Tensor<dim>::Zero();
        else if constexpr (Corrected) return T_[a].full();
        else return T_[a];
    }

    //- The velocity continuity and momentum use: U with the correction.
    Vector<dim> velocity(const ParticleSet<dim>& P, std::size_t b) const {
        if constexpr (Corrected) return Uc_[b];
        else return P.u[b];
    }

    SphSettings<dim> s_;
    Viscosity viscosity_;
    std::vector<double> h_, invh_, pByRho2_;  // h_a, 1/h_a (variable h only), p_a / rho_a^2
    std::vector<double> V_;                   // V_a = m_a / rho_a (Corrected only: the gather's weights)
    std::vector<double> qByRho2_;             // the acoustic damper's q_a / rho_a^2 (with the damper only)
    std::vector<SymmetricTensor<dim>> S_;     // the strain rate (with the pair damping only)
    double invh0_ = 0;                        // 1/h of the settings
    std::vector<SymmetricMoments<dim>> C_;
    std::vector<std::uint8_t> corrected_;
    std::vector<Vector<dim>> Uc_;      // U: the corrected XSPH (Corrected), or the gathered one (continuity transport)
    // T_a = tau_a / rho_a^2: symmetric in the corrected passes (the gather forms it from grad u); the
    // uncorrected ones sum grad u_a into it first, each pair once, and need all dim x dim entries
    std::vector<std::conditional_t<Corrected, SymmetricTensor<dim>, Tensor<dim>>> T_;
    std::vector<double> sigma_;        // each pair once: max_b |h u_ab . x_ab / (r^2 + eta^2)| per particle
    std::vector<Vector<dim>> xsph_;    // each pair once: the XSPH sum per particle
};

}  // namespace msph
