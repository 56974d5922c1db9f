// mSPH: registers the boundary models, 2D and 3D.
#include "boundaries/AdamiBoundary.hpp"
#include "boundaries/DynamicBoundary.hpp"
#include "kernels/CubicSpline.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"

namespace msph {

namespace {

template <int dim>
typename BoundaryModel<dim>::Factory dynamic() {
    return [](const SphSettings<dim>& s, const Dictionary& d) { return std::make_unique<DynamicBoundary<dim>>(s, d); };
}

// The case's kernel compiled into the boundary-from-fluid gather.
template <int dim>
typename BoundaryModel<dim>::Factory adami() {
    return [](const SphSettings<dim>& s, const Dictionary& d) -> std::unique_ptr<BoundaryModel<dim>> {
        if (s.kernel == CubicSpline<dim>::typeName) return std::make_unique<AdamiBoundary<dim, CubicSpline<dim>>>(s, d);
        if (s.kernel == WendlandC2<dim>::typeName) return std::make_unique<AdamiBoundary<dim, WendlandC2<dim>>>(s, d);
        if (s.kernel == QuinticSpline<dim>::typeName) return std::make_unique<AdamiBoundary<dim, QuinticSpline<dim>>>(s, d);
        d.fatal(d.entry("type"), "the adami boundary model has no compiled variant for kernel '" + s.kernel + "'");
    };
}

const Registrar<BoundaryModel<2>::Factory> dynamic2(BoundaryModel<2>::table(), "dynamic", dynamic<2>());
const Registrar<BoundaryModel<3>::Factory> dynamic3(BoundaryModel<3>::table(), "dynamic", dynamic<3>());
const Registrar<BoundaryModel<2>::Factory> adami2(BoundaryModel<2>::table(), "adami", adami<2>());
const Registrar<BoundaryModel<3>::Factory> adami3(BoundaryModel<3>::table(), "adami", adami<3>());

}  // namespace

}  // namespace msph
