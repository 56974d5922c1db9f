// mSPH: a header-only kernel type evaluated at one smoothing length, for the
// pair loops: the normalisation is computed once, not per pair.
#pragma once

namespace msph {

//- A kernel evaluated at one smoothing length.
template <class Kernel, int dim>
struct KernelAt {
    double h, invh, norm, dnorm, support2;
    explicit KernelAt(double h_) : h(h_), invh(1 / h_) {
        norm = Kernel::sigma * (dim == 2 ? invh * invh : invh * invh * invh);
        dnorm = norm * invh;
        support2 = Kernel::support * Kernel::support * h * h;
    }
    double W(double q) const { return norm * Kernel::f(q); }
    double dWdr(double q) const { return dnorm * Kernel::df(q); }
};

}  // namespace msph
