#include "interaction/InteractionPass.hpp"

namespace msph {

template <int dim>
Registry<typename InteractionPass<dim>::Factory>& InteractionPass<dim>::table() {
    static Registry<Factory> r("interaction passes");
    return r;
}

template <int dim>
std::unique_ptr<InteractionPass<dim>> InteractionPass<dim>::New(const SphSettings<dim>& settings,
                                                                const Dictionary& schemes,
                                                                const Dictionary& turbulence) {
    // Check each name against its own list first, so the message says which
    // one is wrong and what would be valid (the kernel: SmoothingKernel::New).
    const std::string model = turbulence.get<std::string>("model");
    checkName(turbulence, turbulence.entry("model"), "viscosity model", "viscosity models", model, keyField(table(), 1),
              "msphInteraction");
    const std::string correction = schemes.getOrDefault<std::string>("kernelCorrection", "none");
    if (schemes.found("kernelCorrection"))
        checkName(schemes, schemes.entry("kernelCorrection"), "kernel correction", "kernel corrections", correction,
                  keyField(table(), 2), "msphInteraction");
    // the pair damping's strain rate comes from the correction's or the SPS model's velocity gradient
    if (settings.pairDamping > 0 && correction == "none" && model != "laminarSPS")
        schemes.fatal(schemes.entry("pairDamping"),
                      "needs a velocity gradient: kernelCorrection completeness, or turbulenceProperties "
                      "model laminarSPS (this case: model '" + model + "', no kernel correction)");
    const std::string key = settings.kernel + "/" + model + "/" + correction;
    const Factory* f = table().find(key);
    if (!f)
        schemes.fatal(schemes.entry("kernel"), "no compiled interaction pass for kernel '" + settings.kernel +
                                                   "', viscosity model '" + model + "' and kernel correction '" +
                                                   correction + "'\n" + table().validList());
    return (*f)(settings, turbulence);
}

template class InteractionPass<2>;
template class InteractionPass<3>;

}  // namespace msph
