#include "timeSchemes/TimeScheme.hpp"

#include <algorithm>
#include <cmath>

namespace msph {

template <int dim>
Registry<typename TimeScheme<dim>::Factory>& TimeScheme<dim>::table() {
    static Registry<Factory> r("time schemes");
    return r;
}

template <int dim>
std::unique_ptr<TimeScheme<dim>> TimeScheme<dim>::New(const Dictionary& schemes) {
    const double cfl = schemes.getPositiveOrDefault("CFL", 0.3);
    if (cfl > 1) schemes.fatal(schemes.entry("CFL"), "must lie in (0, 1]");
    auto scheme = schemes.found("timeScheme") ? table().lookup(schemes, "timeScheme")(schemes)
                                              : (*table().find("predictorCorrector"))(schemes);
    scheme->cfl_ = cfl;
    return scheme;
}

template <int dim>
double TimeScheme<dim>::maxDeltaT(const StepLimits& l, double h) const {
    double dt = l.dtCFL;
    if (l.maxForce > 0) dt = std::min(dt, std::sqrt(h / l.maxForce));
    dt *= cfl_;
    if (l.maxViscosity > 0) dt = std::min(dt, 0.125 * h * h / l.maxViscosity);
    return dt;
}

template <int dim>
void TimeScheme<dim>::update(ParticleSet<dim>& P, const std::vector<Vector<dim>>& x0,
                             const std::vector<Vector<dim>>& u0, const std::vector<double>& rho0, double f,
                             const PassOutput<dim>& r) {
    const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        P.rho[a] = rho0[a] + f * r.drhodt[a];
        if (P.type[a] != fluid) continue;
        P.x[a] = x0[a] + f * r.U[a];
        P.u[a] = u0[a] + f * r.dudt[a];
    }
}

template class TimeScheme<2>;
template class TimeScheme<3>;

}  // namespace msph
