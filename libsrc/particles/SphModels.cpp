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

namespace {

// The distinct values of one '/'-separated field of a table's keys.
template <class Table>
std::set<std::string> keyField(const Table& table, int field) {
    std::set<std::string> values;
    for (const std::string& key : table.names()) {
        std::size_t start = 0;
        for (int i = 0; i < field; ++i) start = key.find('/', start) + 1;
        values.insert(key.substr(start, key.find('/', start) - start));
    }
    return values;
}

// Error unless `name` is among `valid`, listing them.
void checkName(const Dictionary& dict, const Entry& where, const std::string& what, const std::string& plural,
               const std::string& name, const std::set<std::string>& valid, const std::string& library) {
    if (valid.count(name)) return;
    std::string list = "Valid " + plural + " are:";
    for (const auto& v : valid) list += " " + v;
    if (valid.empty()) list += " (none: load " + library + " in system/controlDict libs)";
    dict.fatal(where, "unknown " + what + " '" + name + "'\n" + list);
}

}  // namespace

template <int dim>
std::unique_ptr<InteractionPass<dim>> InteractionPass<dim>::New(const SphSettings<dim>& settings,
                                                                const Dictionary& schemes,
                                                                const Dictionary& turbulence) {
    // Check each name against its own list first, so the message says which
    // one is wrong and what would be valid (the kernel: SmoothingKernel::New).
    const std::string model = turbulence.get<std::string>("model");
    checkName(turbulence, turbulence.entry("model"), "viscosity model", "viscosity models", model, keyField(table(), 1),
              "msphTurbulence");
    const std::string correction = schemes.getOrDefault<std::string>("kernelCorrection", "none");
    if (schemes.found("kernelCorrection"))
        checkName(schemes, schemes.entry("kernelCorrection"), "kernel correction", "kernel corrections", correction,
                  keyField(table(), 2), "msphTurbulence");
    const std::string key = settings.kernel + "/" + model + "/" + correction;
    const Factory* f = table().find(key);
    if (!f)
        schemes.fatal(schemes.entry("kernel"), "no compiled interaction pass for kernel '" + settings.kernel +
                                                   "', viscosity model '" + model + "' and kernel correction '" +
                                                   correction + "'\n" + table().validList());
    return (*f)(settings, turbulence);
}

template <int dim>
Registry<typename DensityFilter<dim>::Factory>& DensityFilter<dim>::table() {
    static Registry<Factory> r("density filters");
    return r;
}

template <int dim>
std::unique_ptr<DensityFilter<dim>> DensityFilter<dim>::New(const SphSettings<dim>& settings, const Dictionary& d) {
    const std::string kernel = d.get<std::string>("kernel");
    checkName(d, d.entry("kernel"), "density-filter kernel", "density-filter kernels", kernel, keyField(table(), 1),
              "msphCorrections");
    const Factory* f = table().find(settings.kernel + "/" + kernel);
    if (!f) d.fatal(d.entry("kernel"), "no compiled density filter for kernel '" + settings.kernel + "'\n" + table().validList());
    return (*f)(settings);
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

template <int dim>
std::vector<std::unique_ptr<FunctionObject<dim>>> FunctionObject<dim>::New(const Dictionary& d, const std::string& caseDir,
                                                                          const std::string& startName,
                                                                          const Context& common) {
    std::vector<std::unique_ptr<FunctionObject>> functions;
    for (const Entry& e : d.entries()) {
        if (e.keyword == "FoamFile") continue;
        if (!e.isDict()) d.fatal(e, "expected a function-object dictionary '{ type ...; }'");
        Context c = common;
        c.name = e.keyword;
        c.outputDir = caseDir + "/postProcessing/" + e.keyword + "/" + startName;
        functions.push_back(table().lookup(*e.dict, "type")(c, *e.dict));
    }
    return functions;
}

template class InteractionPass<2>;
template class InteractionPass<3>;
template class DensityFilter<2>;
template class DensityFilter<3>;
template class BoundaryModel<2>;
template class BoundaryModel<3>;
template class FunctionObject<2>;
template class FunctionObject<3>;

}  // namespace msph
