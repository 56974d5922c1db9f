// mSPH: registers the built-in kernels with SmoothingKernel::table().
#include "kernels/CubicSpline.hpp"
#include "kernels/KernelFunction.hpp"
#include "kernels/QuinticSpline.hpp"
#include "kernels/WendlandC2.hpp"

namespace msph {

namespace {

template <template <int> class K>
SmoothingKernel::Factory factory() {
    return [](int dim) -> std::unique_ptr<SmoothingKernel> {
        if (dim == 2) return std::make_unique<KernelFunction<K<2>, 2>>();
        return std::make_unique<KernelFunction<K<3>, 3>>();
    };
}

const Registrar<SmoothingKernel::Factory> cubic(SmoothingKernel::table(), "cubicSpline", factory<CubicSpline>());
const Registrar<SmoothingKernel::Factory> wendland(SmoothingKernel::table(), "wendlandC2", factory<WendlandC2>());
const Registrar<SmoothingKernel::Factory> quintic(SmoothingKernel::table(), "quinticSpline", factory<QuinticSpline>());

}  // namespace

}  // namespace msph
