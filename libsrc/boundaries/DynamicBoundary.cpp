#include "boundaries/DynamicBoundary.hpp"

namespace msph {

namespace {

template <int dim>
typename BoundaryModel<dim>::Factory factory() {
    return [](const SphSettings<dim>& s, const Dictionary& d) { return std::make_unique<DynamicBoundary<dim>>(s, d); };
}

const Registrar<BoundaryModel<2>::Factory> dynamic2(BoundaryModel<2>::table(), "dynamic", factory<2>());
const Registrar<BoundaryModel<3>::Factory> dynamic3(BoundaryModel<3>::table(), "dynamic", factory<3>());

}  // namespace

}  // namespace msph
