#include "particles/CaseSettings.hpp"

#include "core/Registry.hpp"

#include "particles/PhysicalProperties.hpp"

namespace msph {

template <int dim>
SphSettings<dim> readSphSettings(const std::string& caseDir, const Dictionary& d) {
    SphSettings<dim> s;
    const PhysicalProperties<dim> props(Dictionary::read(caseDir + "/constant/physicalProperties"));
    s.rho0 = props.rho0;
    s.g = props.g;
    s.eos = props.eos;
    s.dx = Dictionary::read(caseDir + "/system/blockParticlesDict").getPositive("dx");

    s.kernel = d.get<std::string>("kernel");
    s.support = SmoothingKernel::New(d, dim)->support();
    const Dictionary& hd = d.subDictOrEmpty("smoothingLength");
    hd.checkKeys({"hdx", "variable"});
    s.h = hd.getPositiveOrDefault("hdx", 1.25) * s.dx;
    s.variableH = hd.getOrDefault<bool>("variable", false);
    s.eta2 = 0.01 * s.h * s.h;

    const Dictionary& cc = d.subDictOrEmpty("completenessCoeffs");
    cc.checkKeys({"minReciprocalCondition"});
    s.minReciprocalCondition = cc.getPositiveOrDefault("minReciprocalCondition", 1e-3);
    if (s.minReciprocalCondition >= 1)
        cc.fatal(cc.entry("minReciprocalCondition"), "must lie in (0, 1): it bounds lambda_min/lambda_max of the moment matrix");

    const std::string momentum = d.getOrDefault<std::string>("momentumGradient", "consistent");
    if (d.found("momentumGradient"))
        checkName(d, d.entry("momentumGradient"), "momentum gradient", "momentum gradients", momentum,
                  {"conservative", "consistent", "stabilised"}, "");
    if (momentum == "conservative") s.momentum = SphSettings<dim>::Momentum::conservative;
    else if (momentum == "stabilised") s.momentum = SphSettings<dim>::Momentum::stabilised;

    // densityDiffusion { type none | molteniColagrossi | fourtakas; delta 0.1; }
    const Dictionary& dd = d.subDictOrEmpty("densityDiffusion");
    dd.checkKeys({"type", "delta"});
    const std::string diffusion = dd.getOrDefault<std::string>("type", "none");
    if (diffusion == "molteniColagrossi") s.densityDiffusion = SphSettings<dim>::Diffusion::molteniColagrossi;
    else if (diffusion == "fourtakas") s.densityDiffusion = SphSettings<dim>::Diffusion::fourtakas;
    else if (diffusion != "none")
        dd.fatal(dd.entry("type"), "unknown density diffusion '" + diffusion +
                                       "'\nValid density diffusions are: fourtakas molteniColagrossi none");
    s.delta = dd.getPositiveOrDefault("delta", 0.1, true);

    // acousticDamper { alpha 0.03; }: the bulk-viscous pressure of SphPass.hpp (0, the default: off)
    const Dictionary& ad = d.subDictOrEmpty("acousticDamper");
    ad.checkKeys({"alpha"});
    s.acousticDamper = ad.getPositiveOrDefault("alpha", 0, true);

    // pairDamping { alpha 0.08; }: artificial viscosity on the unresolved approach of fluid pairs
    // (SphPass.hpp; 0, the default: off)
    const Dictionary& pd = d.subDictOrEmpty("pairDamping");
    pd.checkKeys({"alpha"});
    s.pairDamping = pd.getPositiveOrDefault("alpha", 0, true);

    // boundary { wallViscosity noSlip | freeSlip; }: whether the viscous terms
    // (artificial, laminar, SPS) act between fluid and boundary particles
    const Dictionary& wall = d.subDictOrEmpty("boundary");
    const std::string wallViscosity = wall.getOrDefault<std::string>("wallViscosity", "noSlip");
    if (wallViscosity != "noSlip" && wallViscosity != "freeSlip")
        wall.fatal(wall.entry("wallViscosity"),
                   "unknown wall viscosity '" + wallViscosity + "'\nValid wall viscosities are: freeSlip noSlip");
    s.freeSlipWalls = wallViscosity == "freeSlip";

    const Dictionary& x = d.subDictOrEmpty("xsph");
    x.checkKeys({"epsilon", "continuity"});
    s.xsphEpsilon = x.getPositiveOrDefault("epsilon", 0.5, true);
    if (s.xsphEpsilon > 1) x.fatal(x.entry("epsilon"), "must lie in [0, 1]");
    const std::string continuity = x.getOrDefault<std::string>("continuity", "velocity");
    if (continuity != "velocity" && continuity != "transport")
        x.fatal(x.entry("continuity"),
                "unknown continuity velocity '" + continuity + "'\nValid continuity velocities are: transport velocity");
    s.continuityTransport = continuity == "transport";
    return s;
}

template <int dim>
std::pair<Vector<dim>, Vector<dim>> caseDomain(const Dictionary& schemes, const ParticleSet<dim>& P) {
    if (schemes.found("domain")) {
        const Dictionary& d = schemes.subDict("domain");
        d.checkKeys({"min", "max", "leaving"});
        if (d.found("min") || d.found("max")) {
            const Vector<dim> lo = d.getVector<dim>("min"), hi = d.getVector<dim>("max");
            for (int k = 0; k < dim; ++k)
                if (!(hi[k] > lo[k])) d.fatal(d.entry("max"), "must exceed min along every axis");
            return {lo, hi};
        }
    }
    Vector<dim> lo = P.size() ? P.x[0] : Vector<dim>::Zero(), hi = lo;
    for (const auto& x : P.x) {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    const Vector<dim> size = hi - lo;
    return {lo - size, hi + size};
}

bool domainEscapes(const Dictionary& schemes) {
    if (!schemes.found("domain")) return false;
    const Dictionary& d = schemes.subDict("domain");
    const std::string leaving = d.getOrDefault<std::string>("leaving", "fail");
    if (leaving != "fail" && leaving != "escape")
        d.fatal(d.entry("leaving"), "unknown choice '" + leaving + "'\nValid choices are: fail escape");
    return leaving == "escape";
}

template SphSettings<2> readSphSettings<2>(const std::string&, const Dictionary&);
template SphSettings<3> readSphSettings<3>(const std::string&, const Dictionary&);
template std::pair<Vector<2>, Vector<2>> caseDomain<2>(const Dictionary&, const ParticleSet<2>&);
template std::pair<Vector<3>, Vector<3>> caseDomain<3>(const Dictionary&, const ParticleSet<3>&);

}  // namespace msph
