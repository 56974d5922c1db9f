#include "sampling/EnergyBudget.hpp"

#include <cstdio>

namespace msph {

template <int dim>
EnergyBudget<dim>::EnergyBudget(const typename FunctionObject<dim>::Context& c, const Dictionary& dict)
    : interval_(dict, c.everyCall) {
    dict.checkKeys({"type", "writeInterval"});
    file_.open(c.outputDir + "/energy",
               {std::string("# Energy of the fluid particles [J") + (dim == 2 ? " per m of span" : "") +
                    "]: kinetic sum 1/2 m |u|^2, potential -sum m g.x, internal sum m e(rho) (Tait), total, "
                    "total - total at the first sample",
                "# time\tkinetic\tpotential\tinternal\ttotal\tchange"});
}

template <int dim>
typename EnergyBudget<dim>::Energies EnergyBudget<dim>::of(const SolverView<dim>& v) {
    const auto& P = v.particles;
    const auto& s = v.settings;
    double kinetic = 0, potential = 0, internal = 0;
    for (std::size_t a = 0; a < P.size(); ++a) {  // serial: the same sums for any thread count
        if (P.type[a] != fluid) continue;
        kinetic += 0.5 * P.m[a] * P.u[a].squaredNorm();
        potential -= P.m[a] * s.g.dot(P.x[a]);
        internal += P.m[a] * s.eos.internalEnergy(P.rho[a]);
    }
    return {kinetic, potential, internal};
}

template <int dim>
void EnergyBudget<dim>::execute(const SolverView<dim>& v) {
    if (!interval_.due(v.time)) return;
    const Energies e = of(v);
    if (!sampled_) first_ = e.total();
    sampled_ = true;
    char line[256];
    std::snprintf(line, sizeof line, "%.9g\t%.10g\t%.10g\t%.10g\t%.10g\t%.6g", v.time, e.kinetic, e.potential, e.internal,
                  e.total(), e.total() - first_);
    file_.out() << line;
    file_.endRow();
}

template class EnergyBudget<2>;
template class EnergyBudget<3>;

namespace {
const RegisterFunctionObject<EnergyBudget> registration("energy");
}

}  // namespace msph
