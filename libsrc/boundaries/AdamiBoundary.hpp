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
// p_w is clamped at 0 (rho_w >= rho0, as the dynamic model clamps), so that a
// wall never pulls the fluid; with `pressureFloor hydrostatic` (not in Adami
// et al.) at -rho0 |g| R instead (R = the kernel's support): a wall particle
// above the fluid it sees (a wall rising above the free surface) then carries
// the fluid's pressure continued hydrostatically across the waterline,
// negative by up to rho0 |g| R, which is what balances the push that the
// fluid's own pressure (the p_a/rho_a^2 part of each pair) exerts against
// that dry wall; beyond that the fluid's tension is not passed on. Clamped at
// 0, the dry wall particles push the top edge of still water in a 3D tank
// inward and down at 2.6% of sqrt(g d) within 0.09 s, against 0.7% with the
// hydrostatic floor (unit test Walls.DryAdamiWallHoldsNoForceAtTheWaterline).
// In the dam breaks the floor is not better everywhere (measured 2026-12-17,
// README.md): Lobovsky's sensor 3 comes on time, but Hu & Kashiwagi's point A
// reads 8% higher with SPH at 5 mm and mSPH-T-K's front reaches it 0.04 s
// later at 10 mm, so the default stays 0. A wall particle with no fluid near
// takes rho0. Velocities stay zero: walls enter the viscous terms as fixed.
// The fluid then meets the wall at the pressure it has itself, with no
// density excess to hold it off: no gap and no trapped pressure.
//
// Backstop (not in Adami et al.): a fluid particle whose pressure is low
// (a thin front, spray) is not held off by a wall whose pressure follows
// it, and with laminar viscosity such particles enter the wall layers
// (measured: 136 fluid particles past the floor's first row in
// tutorials/damBreakWall2D with mSPH-T-K, and the run failing). So a fluid
// particle closer than r0 = backstop dx to a boundary particle is pushed off
// it by Monaghan's (1994) repulsive force, in the pass (SphPass.hpp):
//
//   a_a += c0^2 [(r0/r)^4 - (r0/r)^2] x_aw / r^2,   r = |x_aw| < r0
//
// zero at r0 and continuous. The first fluid row sits dx/2 inside the wall
// face and the first wall row dx/2 behind it, so with r0 = 0.75 dx (the
// default) the force acts on a particle nearer the face than dx/4 above a
// wall particle and at the face between two: never on fluid at rest. With
// r0 = 0.5 dx particles slipped between two wall particles (measured).
//
//   system/msphSchemes:  boundary { type adami; backstop 0.75; pressureFloor zero; }
//   backstop 0: none; pressureFloor hydrostatic: p_w >= -rho0 |g| R
#pragma once

#include "kernels/KernelAt.hpp"
#include "particles/SphModels.hpp"

#include <algorithm>
#include <cmath>

namespace msph {

template <int dim, class Kernel>
class AdamiBoundary final : public BoundaryModel<dim> {
public:
    AdamiBoundary(const SphSettings<dim>& s, const Dictionary& dict) : s_(s) {
        dict.checkKeys({"type", "wallViscosity", "backstop", "pressureFloor"});
        const std::string floor = dict.getOrDefault<std::string>("pressureFloor", "zero");
        if (floor != "hydrostatic" && floor != "zero")
            dict.fatal(dict.entry("pressureFloor"),
                       "unknown pressure floor '" + floor + "'\nValid pressure floors are: hydrostatic zero");
        hydrostaticFloor_ = floor == "hydrostatic";
        const double f = dict.getPositiveOrDefault("backstop", 0.75, true);
        if (f >= 1) dict.fatal(dict.entry("backstop"), "must lie in [0, 1): a fraction of dx (the fluid sits dx from the wall particles)");
        backstop_ = f * s.dx;
    }

    bool integratesDensity() const override { return false; }
    double backstop() const override { return backstop_; }

    void correct(ParticleSet<dim>& P) const override {
        const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a)
            if (P.type[a] == boundary) P.u[a].setZero();
    }

    void prePass(ParticleSet<dim>& P, const std::vector<double>& p, const NeighbourList<dim>& neighbours) override {
        const std::size_t n = P.size();
        const KernelAt<Kernel, dim> k(s_.h);
        // the hydrostatic term's most negative, or 0 (rho_w >= rho0)
        const double pMin = hydrostaticFloor_ ? -s_.rho0 * s_.g.norm() * Kernel::support * s_.h : 0.0;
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
            P.rho[w] = sumW > 0 ? s_.eos.density(std::max((sumPW + sumRhoXW) / sumW, pMin)) : s_.rho0;
        }
    }

private:
    SphSettings<dim> s_;
    double backstop_ = 0;
    bool hydrostaticFloor_ = false;  // pressureFloor hydrostatic, or zero (the default)
};

}  // namespace msph
