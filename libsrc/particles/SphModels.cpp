#include "particles/SphModels.hpp"

#include <set>

namespace msph {

Registry<SmoothingKernel::Factory>& SmoothingKernel::table() {
    static Registry<Factory> r("kernels");
    return r;
}

std::unique_ptr<SmoothingKernel> SmoothingKernel::New(const Dictionary& schemes, int dim) {
    return table().lookup(schemes, "kernel")(dim);
}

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
    // one is wrong and what would be valid.
    SmoothingKernel::table().lookup(schemes, "kernel");
    const std::string model = turbulence.get<std::string>("model");
    std::set<std::string> models;
    for (const std::string& key : table().names()) models.insert(key.substr(key.find('/') + 1));
    if (!models.count(model)) {
        std::string list = "Valid viscosity models are:";
        for (const auto& m : models) list += " " + m;
        if (models.empty()) list += " (none: load msphTurbulence in system/controlDict libs)";
        turbulence.fatal(turbulence.entry("model"), "unknown viscosity model '" + model + "'\n" + list);
    }
    const std::string key = settings.kernel + "/" + model;
    const Factory* f = table().find(key);
    if (!f)
        schemes.fatal(schemes.entry("kernel"), "no compiled interaction pass for kernel '" + settings.kernel +
                                                   "' with viscosity model '" + model + "'\n" + table().validList());
    return (*f)(settings, turbulence);
}

template <int dim>
Registry<typename BoundaryModel<dim>::Factory>& BoundaryModel<dim>::table() {
    static Registry<Factory> r("boundary models");
    return r;
}

template <int dim>
std::unique_ptr<BoundaryModel<dim>> BoundaryModel<dim>::New(const SphSettings<dim>& settings,
                                                            const Dictionary& dict) {
    return table().lookup(dict, "type")(settings, dict);
}

template <int dim>
Registry<typename FunctionObject<dim>::Factory>& FunctionObject<dim>::table() {
    static Registry<Factory> r("function objects");
    return r;
}

template class InteractionPass<2>;
template class InteractionPass<3>;
template class BoundaryModel<2>;
template class BoundaryModel<3>;
template class FunctionObject<2>;
template class FunctionObject<3>;

}  // namespace msph
