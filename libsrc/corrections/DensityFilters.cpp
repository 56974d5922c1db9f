// mSPH: registers the density filters and particle shifting for every built-in kernel, 2D and 3D.
#include "corrections/DensityFilters.hpp"
#include "corrections/ParticleShifting.hpp"

#include "kernels/CubicSpline.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"

namespace msph {

namespace {

template <int dim, template <int> class K>
void addFilters() {
    DensityFilter<dim>::table().add(std::string(K<dim>::typeName) + "/shepard", [](const SphSettings<dim>& s) {
        return std::make_unique<ReinitialiseDensity<dim, K<dim>, false>>(s);
    });
    DensityFilter<dim>::table().add(std::string(K<dim>::typeName) + "/completeness", [](const SphSettings<dim>& s) {
        return std::make_unique<ReinitialiseDensity<dim, K<dim>, true>>(s);
    });
    ParticleShifting<dim>::table().add(K<dim>::typeName, [](const SphSettings<dim>& s,
                                                             const typename ParticleShifting<dim>::Coeffs& c) {
        return std::make_unique<FickianShifting<dim, K<dim>>>(s, c);
    });
}

template <int dim>
void addAll() {
    addFilters<dim, CubicSpline>();
    addFilters<dim, WendlandC2>();
    addFilters<dim, QuinticSpline>();
}

const struct Registration {
    Registration() {
        addAll<2>();
        addAll<3>();
    }
} registration;

}  // namespace

}  // namespace msph
