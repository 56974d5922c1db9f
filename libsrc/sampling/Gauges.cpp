#include "sampling/Gauges.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace msph {

template <int dim>
Gauges<dim>::Gauges(const typename FunctionObject<dim>::Context& c, const Dictionary& dict)
    : name_(c.name), sampler_(c.settings), interval_(dict, c.everyCall) {
    dict.checkKeys({"type", "gaugeLocations", "method", "writeInterval"});
    locations_ = readLocations<dim>(dict, "gaugeLocations", c);
    warned_.assign(locations_.size(), false);
    const std::string method = dict.getOrDefault<std::string>("method", "highest");
    if (method == "integral") method_ = Method::integral;
    else if (method != "highest")
        dict.fatal(dict.entry("method"), "unknown gauge method '" + method + "'\nValid methods are: highest integral");
    const std::string definition =
        method_ == Method::integral
            ? "height [m]: the fluid fraction sum_(b fluid) V_b W(x - x_b) integrated along -g from 2h below the gauge "
              "location upwards (0: no fluid on the line)"
            : "height [m]: along -g from the gauge location to the highest point where the fluid "
              "fraction sum_(b fluid) V_b W(x - x_b) >= 0.5 (0: no fluid on the line)";
    file_ = std::make_unique<SampleFile>(c.outputDir + "/height", locations_, std::vector<std::string>{definition});
}

template <int dim>
double Gauges<dim>::height(const SolverView<dim>& v, const PointSampler<dim>& sampler, const Vector<dim>& foot,
                           Method method) {
    const auto& P = v.particles;
    const Vector<dim> up = v.settings.g.norm() > 0 ? Vector<dim>(-v.settings.g.normalized()) : Vector<dim>::Unit(dim - 1);
    // start above the highest fluid particle within the support of the line
    const double reach2 = std::pow(v.settings.support * sampler.h(), 2);
    double top = -1e300;
    for (std::size_t a = 0; a < P.size(); ++a) {
        if (P.type[a] != fluid) continue;
        const Vector<dim> d = P.x[a] - foot;
        const double s = up.dot(d);
        if ((d - s * up).squaredNorm() < reach2) top = std::max(top, s);
    }
    const double R = v.settings.support * sampler.h();
    if (top < (method == Method::integral ? -R : 0)) return 0;  // no fluid that the line sees
    top += R;
    if (method == Method::integral) {  // trapezoidal rule from R below the foot, alpha = 0 at both ends
        const double ds = 0.125 * sampler.h();
        double sum = 0;
        for (double s = -R + ds; s < top; s += ds) sum += sampler.fluidFraction(v, foot + s * up);
        return sum * ds;
    }
    const double step = 0.25 * sampler.h();
    auto wet = [&](double s) { return sampler.fluidFraction(v, foot + s * up) >= 0.5; };
    for (double s = top; s >= 0; s -= step) {
        if (!wet(s)) continue;
        double lo = s, hi = s + step;  // wet at lo, dry at hi
        for (int i = 0; i < 30; ++i) {
            const double mid = 0.5 * (lo + hi);
            (wet(mid) ? lo : hi) = mid;
        }
        return lo;
    }
    return 0;
}

template <int dim>
void Gauges<dim>::execute(const SolverView<dim>& v) {
    if (!interval_.due(v.time)) return;
    file_->beginRow(v.time);
    for (std::size_t i = 0; i < locations_.size(); ++i) {
        const double hgt = height(v, sampler_, locations_[i], method_);
        if (hgt == 0 && !warned_[i]) {
            std::cout << name_ << ": gauge " << i << " finds no fluid on its line at t = " << v.time
                      << " s: it writes 0 there (said once)\n";
            warned_[i] = true;
        }
        file_->add(hgt);
    }
    file_->endRow();
}

template class Gauges<2>;
template class Gauges<3>;

namespace {
const RegisterFunctionObject<Gauges> registration("gauges");
}

}  // namespace msph
