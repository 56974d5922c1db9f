// mSPH: a header-only kernel type seen through the SmoothingKernel interface.
#pragma once

#include "particles/SphModels.hpp"

#include <cmath>

namespace msph {

template <class K, int dim>
class KernelFunction final : public SmoothingKernel {
public:
    double support() const override { return K::support; }
    double W(double r, double h) const override { return K::sigma / std::pow(h, dim) * K::f(r / h); }
    double dWdr(double r, double h) const override { return K::sigma / std::pow(h, dim + 1) * K::df(r / h); }
    double d2Wdr2(double r, double h) const override { return K::sigma / std::pow(h, dim + 2) * K::d2f(r / h); }
};

}  // namespace msph
