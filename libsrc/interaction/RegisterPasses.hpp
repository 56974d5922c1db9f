// mSPH: registers the compiled passes of one dimension: every built-in kernel
// x viscosity model (artificial, laminar, laminarSPS) x kernel correction
// (none, completeness). Included once per dimension, so the two dimensions
// compile in parallel.
#pragma once

#include "kernels/CubicSpline.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"
#include "turbulence/ArtificialViscosity.hpp"
#include "turbulence/LaminarSPS.hpp"
#include "turbulence/LaminarViscosity.hpp"
#include "interaction/SphPass.hpp"

namespace msph {

template <int dim, template <int> class K, class V, bool Corrected>
void addPass() {
    InteractionPass<dim>::table().add(
        std::string(K<dim>::typeName) + "/" + V::typeName + "/" + (Corrected ? "completeness" : "none"),
        [](const SphSettings<dim>& s, const Dictionary& turbulence) {
            return std::make_unique<SphPass<dim, K<dim>, V, Corrected>>(s, turbulence);
        });
}

template <int dim, template <int> class K>
void addKernel() {
    addPass<dim, K, ArtificialViscosity, false>();
    addPass<dim, K, LaminarViscosity, false>();
    addPass<dim, K, LaminarSPS, false>();
    addPass<dim, K, ArtificialViscosity, true>();
    addPass<dim, K, LaminarViscosity, true>();
    addPass<dim, K, LaminarSPS, true>();
}

template <int dim>
void addPasses() {
    addKernel<dim, CubicSpline>();
    addKernel<dim, WendlandC2>();
    addKernel<dim, QuinticSpline>();
}

}  // namespace msph
