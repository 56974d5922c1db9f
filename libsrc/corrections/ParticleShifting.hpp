// mSPH: Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012, J.
// Comput. Phys. 231:1499; the diffusion coefficient of Skillen, Lind,
// Stansby & Rogers 2013, Comput. Methods Appl. Mech. Engrg. 265:163, as
// DualSPHysics' `Shifting`). Not in the paper: an option, off by default.
// After every full step, for each fluid particle a (b all, plain gradient):
//   grad C_a = sum_b V_b grad_a W_ab                  (the gradient of the particle concentration)
//   div r_a  = -sum_b V_b x_ab . grad_a W_ab          (dim inside the fluid, less at a free surface)
//   delta r_a = -A h |u_a| dt f_a grad C_a,  f_a = min(1, (div r_a - t) / (dim - t))   where div r_a >= t, else 0
// with |delta r_a| at most 0.1 dx, so particles move from crowded to sparse
// regions, by a distance of the order of the step's own displacement times
// the disorder. A particle at a free surface (div r below t = freeSurface:
// 1.5 in 2D, 2.75 in 3D, DualSPHysics' defaults) is not moved: there grad C
// is the surface's, not disorder's; below the surface the shift ramps up
// with div r (DualSPHysics' factor), so the rows under it are not pushed
// into it. Boundary particles are never moved; they count in C, so fluid
// next to a wall is pushed off it, never through it. correctFields (default
// yes; Lind et al.) moves the density and velocity with the particle by
// their Taylor expansion, rho_a += delta r_a . grad rho_a, u_a += (grad u_a)
// delta r_a, with grad phi_a = sum_(b fluid) V_b (phi_b - phi_a) grad_a W_ab;
// no keeps them (DualSPHysics). nearWalls (default yes) shifts fluid within
// a boundary particle's support too; no leaves it where it is (DualSPHysics'
// "ignore bound"): a thin sheet on a floor is then not lifted off it.
//
//   system/msphSchemes:
//     particleShifting { type fickian; coefficient 2; freeSurface 1.5; correctFields yes; nearWalls yes; }
#pragma once

#include "particles/SphModels.hpp"
#include "kernels/KernelAt.hpp"

#include <algorithm>
#include <cmath>

namespace msph {

template <int dim, class Kernel>
class FickianShifting final : public ParticleShifting<dim> {
public:
    FickianShifting(const SphSettings<dim>& s, const typename ParticleShifting<dim>::Coeffs& c) : s_(s), c_(c) {}

    long apply(ParticleSet<dim>& P, const NeighbourList<dim>& neighbours, double dt) override {
        const std::size_t n = P.size();
        shift_.resize(n);
        h_.resize(n);
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) h_[a] = s_.smoothingLength(P.rho[a]);
        if (c_.correctFields) {
            rho_ = P.rho;
            u_ = P.u;
        }
        const KernelAt<Kernel, dim> k0(s_.h);
        const double maxShift = 0.1 * s_.dx;
        long surface = 0;
#pragma omp parallel for schedule(static) reduction(+ : surface)
        for (std::size_t a = 0; a < n; ++a) {
            shift_[a].setZero();
            if (P.type[a] != fluid) continue;
            Vector<dim> gradC = Vector<dim>::Zero(), gradRho = Vector<dim>::Zero();
            Eigen::Matrix<double, dim, dim> gradU = Eigen::Matrix<double, dim, dim>::Zero();  // d u_i / d x_j
            double divr = 0;
            bool nearWall = false;
            const double rho_a = P.rho[a];
            const Vector<dim> u_a = P.u[a];
            neighbours.forEach(a, [&](std::size_t b) {
                const Vector<dim> x_ab = P.x[a] - P.x[b];
                const KernelAt<Kernel, dim> k = s_.variableH ? KernelAt<Kernel, dim>(0.5 * (h_[a] + h_[b])) : k0;
                const double r2 = x_ab.squaredNorm();
                if (r2 >= k.support2 || r2 == 0) return;
                const double r = std::sqrt(r2);
                nearWall = nearWall || P.type[b] != fluid;
                const double VdW = P.m[b] / P.rho[b] * k.dWdr(r * k.invh) / r;  // V_b grad_a W_ab = VdW x_ab
                gradC += VdW * x_ab;
                divr -= VdW * r2;
                if (c_.correctFields && P.type[b] == fluid) {
                    gradRho += (VdW * (P.rho[b] - rho_a)) * x_ab;
                    gradU.noalias() += (VdW * (P.u[b] - u_a)) * x_ab.transpose();
                }
            });
            if (divr < c_.freeSurface) {
                ++surface;
                continue;
            }
            if (nearWall && !c_.nearWalls) continue;
            const double f = std::min(1.0, (divr - c_.freeSurface) / (dim - c_.freeSurface));
            Vector<dim> shift = (-c_.coefficient * h_[a] * u_a.norm() * dt * f) * gradC;
            const double length = shift.norm();
            if (length > maxShift) shift *= maxShift / length;
            shift_[a] = shift;
            if (c_.correctFields) {
                rho_[a] += gradRho.dot(shift);
                u_[a] += gradU * shift;
            }
        }
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) P.x[a] += shift_[a];
        if (c_.correctFields) {
            P.rho.swap(rho_);
            P.u.swap(u_);
        }
        return surface;
    }

private:
    SphSettings<dim> s_;
    typename ParticleShifting<dim>::Coeffs c_;
    std::vector<Vector<dim>> shift_, u_;
    std::vector<double> h_, rho_;
};

}  // namespace msph
