// mSPH: the smoothing-kernel family: interface and selector (msphKernels registers the built-in kernels).
#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"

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

    using Factory = std::function<std::unique_ptr<SmoothingKernel>(int dim)>;
    static Registry<Factory>& table();
    static std::unique_ptr<SmoothingKernel> New(const Dictionary& schemes, int dim);
};

}  // namespace msph
