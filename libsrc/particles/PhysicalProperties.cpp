#include "particles/PhysicalProperties.hpp"

namespace msph {

template <int dim>
PhysicalProperties<dim>::PhysicalProperties(const Dictionary& dict) {
    dict.checkKeys({"rho0", "g", "equationOfState"});
    rho0 = dict.getPositive("rho0");
    g = dict.getVector<dim>("g");
    const Dictionary& e = dict.subDict("equationOfState");
    e.checkKeys({"type", "c0", "coefSound", "Umax"});
    const std::string type = e.get<std::string>("type");
    if (type != "tait") e.fatal(e.entry("type"), "unknown equation of state '" + type + "'\nValid equations of state are: tait");
    double c0 = 0;
    if (e.found("c0")) {
        if (e.found("coefSound")) e.fatal(e.entry("coefSound"), "give either c0 or coefSound with Umax, not both");
        c0 = e.getPositive("c0");
    } else if (e.found("coefSound")) {
        c0 = e.getPositive("coefSound") * e.getPositive("Umax");
    } else {
        e.fatal("c0", "keyword 'c0' (or 'coefSound' with 'Umax') is missing in 'equationOfState'");
    }
    eos = TaitEquation(rho0, c0);
}

template struct PhysicalProperties<2>;
template struct PhysicalProperties<3>;

}  // namespace msph
