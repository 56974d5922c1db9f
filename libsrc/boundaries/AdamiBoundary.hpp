// mSPH: boundary particles whose pressure follows the fluid (Adami, Hu &
// Adams 2012, J. Comput. Phys. 231:7057-7075, Eq. 27, fixed walls):
//
//   p_w   = [ sum_f p_f W_wf + g . sum_f rho_f x_wf W_wf ] / sum_f W_wf     (f: fluid within 2h of w)
//   rho_w = rho0 (1 + p_w/B)^(1/7)                                          (the Tait equation inverted)
//
// x_wf = x_w - x_f; the g term adds the hydrostatic pressure between the fluid
// and the wall particle, so a deeper wall layer carries more. Evaluated before
// every evaluation of the rates (a boundary-from-fluid gather, the kernel of
// the case compiled in); boundary particles then do not integrate continuity.
// Negative p_w is clamped to 0 (rho_w >= rho0), as the dynamic model clamps,
// so that a wall never pulls the fluid; a wall particle with no fluid near
// takes rho0. Velocities stay zero: walls enter the viscous terms as fixed.
// The fluid then meets the wall at the pressure it has itself, with no
// density excess to hold it off: no gap and no trapped pressure. Known
// weakness (measured in tutorials/lobovsky2D): fast impact jets can pass
// through 3 layers; nothing else stops them.
//
//   system/msphSchemes:  boundary { type adami; }
#pragma once

#include "kernels/KernelAt.hpp"
#include "particles/SphModels.hpp"

#include <cmath>

namespace msph {

template <int dim, class Kernel>
class AdamiBoundary final : public BoundaryModel<dim> {
public:
    AdamiBoundary(const SphSettings<dim>& s, const Dictionary& dict) : s_(s) { dict.checkKeys({"type", "wallViscosity"}); }

    bool integratesDensity() const override { return false; }

    void correct(ParticleSet<dim>& P) const override {
        const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a)
            if (P.type[a] == boundary) P.u[a].setZero();
    }

    void prePass(ParticleSet<dim>& P, const std::vector<double>& p, const NeighbourList<dim>& neighbours) override {
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k(s_.h);
#pragma omp parallel for schedule(static)
        for (std::size_t w = 0; w < n; ++w) {
            if (P.type[w] != boundary) continue;
            const Vector<dim> x_w = P.x[w];
            double sumW = 0, sumPW = 0, sumRhoXW = 0;
            neighbours.forEach(w, [&](std::size_t f) {
                if (P.type[f] != fluid) return;
                const Vector<dim> x_wf = x_w - P.x[f];
                const double r2 = x_wf.squaredNorm();
                if (r2 >= k.support2) return;
                const double W = k.W(std::sqrt(r2) * k.invh);
                sumW += W;
                sumPW += p[f] * W;
                sumRhoXW += P.rho[f] * s_.g.dot(x_wf) * W;
            });
            const double p_w = sumW > 0 ? (sumPW + sumRhoXW) / sumW : 0;
            P.rho[w] = p_w > 0 ? s_.eos.density(p_w) : s_.rho0;
        }
    }

private:
    SphSettings<dim> s_;
};

}  // namespace msph
