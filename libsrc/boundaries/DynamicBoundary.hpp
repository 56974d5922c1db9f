// mSPH: dynamic boundary particles (Crespo et al. 2007; paper section 3.3).
// Boundary particles obey continuity and the equation of state but do not
// move; their density excess is what repels the fluid. After every update the
// density is clamped to rho >= rho0 (as DualSPHysics does) so a wall never
// pulls fluid towards it. They are never re-initialised by a density filter.
//
//   system/msphSchemes:  boundary { type dynamic; }
#pragma once

#include "particles/SphModels.hpp"

namespace msph {

template <int dim>
class DynamicBoundary final : public BoundaryModel<dim> {
public:
    DynamicBoundary(const SphSettings<dim>& s, const Dictionary& dict) : rho0_(s.rho0) { dict.checkKeys({"type", "wallViscosity"}); }

    void correct(ParticleSet<dim>& P) const override {
        const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a)
            if (P.type[a] == boundary) {
                P.u[a].setZero();
                if (P.rho[a] < rho0_) P.rho[a] = rho0_;
            }
    }

private:
    double rho0_;
};

}  // namespace msph
