// mSPH: the smoothing-kernel family: interface and selector (msphKernels registers the built-in kernels).
#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"

#include <algorithm>
#include <functional>
#include <memory>

namespace msph {

//- A smoothing kernel W(r, h) for one dimension. Built-in kernels are also
//  small header-only types that the compiled passes inline; this interface is
//  for look-up by name, tests and tabulation.
class SmoothingKernel {
public:
    virtual ~SmoothingKernel() = default;
    virtual double support() const = 0;                    // radius / h
    virtual double W(double r, double h) const = 0;
    virtual double dWdr(double r, double h) const = 0;
    //- For the lattice analysis (LatticeStability.hpp); a kernel without its own takes the
    //  central difference of dWdr (one-sided within 1e-6 h of r = 0).
    virtual double d2Wdr2(double r, double h) const {
        const double e = 1e-6 * h, lo = std::max(r - e, 0.0);
        return (dWdr(r + e, h) - dWdr(lo, h)) / (r + e - lo);
    }

    using Factory = std::function<std::unique_ptr<SmoothingKernel>(int dim)>;
    static Registry<Factory>& table();
    static std::unique_ptr<SmoothingKernel> New(const Dictionary& schemes, int dim);
};

}  // namespace msph
