// mSPH: the viscosity models' coefficients, read from constant/turbulenceProperties.
// (Their pair terms are inline in the headers: the interaction passes
// compile them into their loops.)
#include "turbulence/ArtificialViscosity.hpp"
#include "turbulence/LaminarSPS.hpp"
#include "turbulence/LaminarViscosity.hpp"

namespace msph {

ArtificialViscosity::ArtificialViscosity(const Dictionary& turbulence, double /*dx*/) {
    const Dictionary& coeffs = turbulence.subDictOrEmpty("artificialCoeffs");
    coeffs.checkKeys({"alpha"});
    alpha = coeffs.getPositiveOrDefault("alpha", 0.08, true);
}

LaminarViscosity::LaminarViscosity(const Dictionary& turbulence, double /*dx*/) {
    const Dictionary& coeffs = turbulence.subDictOrEmpty("laminarCoeffs");
    coeffs.checkKeys({"nu"});
    nu0 = coeffs.getPositiveOrDefault("nu", 1e-6, true);
}

LaminarSPS::LaminarSPS(const Dictionary& turbulence, double dx) : Delta(dx) {
    const Dictionary& coeffs = turbulence.subDictOrEmpty("laminarSPSCoeffs");
    coeffs.checkKeys({"nu", "Cs", "CI"});
    laminar.nu0 = coeffs.getPositiveOrDefault("nu", 1e-6, true);
    Cs = coeffs.getPositiveOrDefault("Cs", 0.12, true);
    CI = coeffs.getPositiveOrDefault("CI", 0.00066, true);
}

}  // namespace msph
