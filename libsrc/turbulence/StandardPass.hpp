// mSPH: the fused interaction pass of standard weakly compressible SPH, for
// one compile-time (dimension, kernel, viscosity model) combination.
//
//   continuity (Eq. 8)  d rho_a/dt = sum_b m_b u_ab . grad_a W_ab     a fluid and boundary, b all
//   momentum   (Eq. 9)  d u_a/dt   = -sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2) grad_a W_ab
//                                    + viscosity + g                  a fluid, b all
//   XSPH       (Eq. 24) U_a = u_a + epsilon sum_b (m_b/rho_ab) u_ba W_ab  a fluid, b fluid
//   time step  (Eq. 30) sigma_a = max_b |h u_ab . x_ab / (r^2 + eta^2)|
//
// Each particle gathers over its own neighbours and writes only its own
// values, so the result is the same for any thread count.
#pragma once

#include "particles/SphModels.hpp"

#include <algorithm>
#include <cmath>

namespace msph {

template <int dim, class Kernel, class Viscosity>
class StandardPass final : public InteractionPass<dim> {
public:
    StandardPass(const SphSettings<dim>& s, const Dictionary& turbulence) : s_(s), viscosity_(turbulence, s) {}

    void compute(const PassInput<dim>& in, PassOutput<dim>& out) const override {
        const auto& P = in.particles;
        const std::size_t n = P.size();
        const double h = s_.h, invh = 1 / h, eta2 = s_.eta2;
        const double norm = Kernel::sigma / std::pow(h, dim), dnorm = norm * invh;
        const double support2 = Kernel::support * Kernel::support * h * h;
        const double epsilon = s_.xsphEpsilon;
        double dtCFL = 1e300, maxForce = 0;

#pragma omp parallel for schedule(static) reduction(min : dtCFL) reduction(max : maxForce)
        for (std::size_t a = 0; a < n; ++a) {
            const bool fluidA = P.type[a] == fluid;
            const Vector<dim> x_a = P.x[a], u_a = P.u[a];
            const double rho_a = P.rho[a], c_a = in.c[a];
            const double Prho_a = in.p[a] / (rho_a * rho_a);
            double drho = 0, sigma = 0;
            Vector<dim> acc = Vector<dim>::Zero(), xsph = Vector<dim>::Zero();

            in.cells.forEachCandidate(a, [&](std::size_t b) {
                // Fixed boundary particles only integrate continuity, and
                // boundary-boundary pairs have u_ab = 0.
                if (b == a || (!fluidA && P.type[b] != fluid)) return;
                const Vector<dim> x_ab = x_a - P.x[b];
                const double r2 = x_ab.squaredNorm();
                if (r2 >= support2) return;
                const double r = std::sqrt(r2), q = r * invh;
                const Vector<dim> gradW_ab = x_ab * (dnorm * Kernel::df(q) / r);
                const Vector<dim> u_ab = u_a - P.u[b];
                const double m_b = P.m[b], rho_b = P.rho[b];
                drho += m_b * u_ab.dot(gradW_ab);
                const double ux_ab = u_ab.dot(x_ab);
                sigma = std::max(sigma, std::abs(h * ux_ab / (r2 + eta2)));
                if (!fluidA) return;
                acc -= m_b * (Prho_a + in.p[b] / (rho_b * rho_b)) * gradW_ab;
                acc += viscosity_.acceleration(m_b, rho_a, rho_b, c_a, in.c[b], ux_ab, r2, h, eta2, gradW_ab);
                if (P.type[b] == fluid) xsph -= (m_b / (0.5 * (rho_a + rho_b)) * norm * Kernel::f(q)) * u_ab;
            });

            out.drhodt[a] = drho;
            dtCFL = std::min(dtCFL, h / (c_a + sigma));
            if (fluidA) {
                acc += s_.g;
                out.dudt[a] = acc;
                out.U[a] = u_a + epsilon * xsph;
                maxForce = std::max(maxForce, acc.norm());
            } else {
                out.dudt[a].setZero();
                out.U[a] = u_a;
            }
        }
        out.dtCFL = dtCFL;
        out.maxForce = maxForce;
    }

private:
    SphSettings<dim> s_;
    Viscosity viscosity_;
};

}  // namespace msph
