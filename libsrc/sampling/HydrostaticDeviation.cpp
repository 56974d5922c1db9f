#include "sampling/HydrostaticDeviation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace msph {

template <int dim>
HydrostaticDeviation<dim>::HydrostaticDeviation(const typename FunctionObject<dim>::Context& c, const Dictionary& dict)
    : interval_(dict, c.everyCall) {
    dict.checkKeys({"type", "writeInterval"});
    file_.open(c.outputDir + "/deviation",
               {"# p - rho0 |g| (z_s - z) of fluid particles [Pa]: interior (deeper than 2h, no wall within 2h) and surface",
                "# (within 2h of z_s, no wall within 2h); z_s = top fluid particle + dx/2; d = depth [m]; max|u| [m/s]",
                "# time\td\tstd_interior\tmax_interior\tstd_surface\tmax_surface\tmax|u|"});
}

template <int dim>
void HydrostaticDeviation<dim>::execute(const SolverView<dim>& v) {
    if (!interval_.due(v.time)) return;
    const auto& P = v.particles;
    const auto& s = v.settings;
    const double g = s.g.norm(), support = s.support * s.h;
    const Vector<dim> up = g > 0 ? Vector<dim>(-s.g / g) : Vector<dim>::Unit(dim - 1);
    double top = -1e300, bottom = 1e300, maxSpeed = 0;
    for (std::size_t a = 0; a < P.size(); ++a)
        if (P.type[a] == fluid) {
            top = std::max(top, up.dot(P.x[a]));
            bottom = std::min(bottom, up.dot(P.x[a]));
            maxSpeed = std::max(maxSpeed, P.u[a].norm());
        }
    const double zs = top + 0.5 * s.dx, depth = zs - (bottom - 0.5 * s.dx);
    struct Stats {
        double sum = 0, sum2 = 0, max = 0;
        long n = 0;
        void add(double x) {
            sum += x;
            sum2 += x * x;
            max = std::max(max, std::abs(x));
            ++n;
        }
        double std() const { return n ? std::sqrt(std::max(sum2 / n - (sum / n) * (sum / n), 0.0)) : std::nan(""); }
    } interior, surface;
    for (std::size_t a = 0; a < P.size(); ++a) {
        if (P.type[a] != fluid) continue;
        bool nearWall = false;
        v.neighbours.forEach(a, [&](std::size_t b) {
            if (P.type[b] == boundary && (P.x[a] - P.x[b]).squaredNorm() < support * support) nearWall = true;
        });
        if (nearWall) continue;
        const double below = zs - up.dot(P.x[a]);
        const double deviation = v.p[a] - s.rho0 * g * below;
        (below > support ? interior : surface).add(deviation);
    }
    char line[256];
    std::snprintf(line, sizeof line, "%.9g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g", v.time, depth, interior.std(), interior.max,
                  surface.std(), surface.max, maxSpeed);
    file_.out() << line;
    file_.endRow();
}

template class HydrostaticDeviation<2>;
template class HydrostaticDeviation<3>;

namespace {
const RegisterFunctionObject<HydrostaticDeviation> registration("hydrostaticDeviation");
}

}  // namespace msph
