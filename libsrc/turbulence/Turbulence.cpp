// mSPH: registers the compiled interaction passes: every built-in kernel with
// every viscosity model of this library, in 2D and 3D.
#include "kernels/CubicSpline.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"
#include "turbulence/ArtificialViscosity.hpp"
#include "turbulence/StandardPass.hpp"

namespace msph {

namespace {

template <int dim, template <int> class K, class V>
void addPass() {
    InteractionPass<dim>::table().add(std::string(K<dim>::typeName) + "/" + V::typeName,
                                      [](const SphSettings<dim>& s, const Dictionary& turbulence) {
                                          return std::make_unique<StandardPass<dim, K<dim>, V>>(s, turbulence);
                                      });
}

template <int dim, class V>
void addForAllKernels() {
    addPass<dim, CubicSpline, V>();
    addPass<dim, WendlandC2, V>();
    addPass<dim, QuinticSpline, V>();
}

const struct Registration {
    Registration() {
        addForAllKernels<2, ArtificialViscosity>();
        addForAllKernels<3, ArtificialViscosity>();
    }
} registration;

}  // namespace

}  // namespace msph
