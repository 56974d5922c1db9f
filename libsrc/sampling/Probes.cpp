#include "sampling/Probes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace msph {

SampleInterval::SampleInterval(const Dictionary& dict, bool everyCall) : everyCall_(everyCall) {
    interval_ = dict.getPositiveOrDefault("writeInterval", 0.0, true);
}

bool SampleInterval::dueAt(double time) const {
    return everyCall_ || interval_ == 0 || time >= next_ - 1e-9 * interval_;
}

bool SampleInterval::due(double time) {
    if (everyCall_ || interval_ == 0) return true;
    if (!dueAt(time)) return false;
    next_ = (std::floor(time / interval_ + 1e-9) + 1) * interval_;
    return true;
}

template <int dim>
std::vector<Vector<dim>> readLocations(const Dictionary& dict, const std::string& key,
                                       const typename FunctionObject<dim>::Context& c) {
    const std::vector<Vector<dim>> points = dict.getVectorList<dim>(key);
    if (points.empty()) dict.fatal(dict.entry(key), "the list is empty: give at least one point");
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int d = 0; d < dim; ++d)
            if (points[i][d] < c.domainMin[d] || points[i][d] > c.domainMax[d]) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "point %zu lies outside the domain (component %d = %g, domain [%g, %g])",
                              i, d, points[i][d], c.domainMin[d], c.domainMax[d]);
                dict.fatal(dict.entry(key), buf);
            }
    return points;
}

template std::vector<Vector<2>> readLocations<2>(const Dictionary&, const std::string&, const FunctionObject<2>::Context&);
template std::vector<Vector<3>> readLocations<3>(const Dictionary&, const std::string&, const FunctionObject<3>::Context&);

template <int dim>
Probes<dim>::Probes(const typename FunctionObject<dim>::Context& c, const Dictionary& dict)
    : name_(c.name), sampler_(c.settings), interval_(dict, c.everyCall) {
    dict.checkKeys({"type", "fields", "probeLocations", "writeInterval", "offset", "normal", "minFluidFraction"});
    if (dict.found("normal")) {
        normal_ = dict.getVector<dim>("normal");
        if (normal_.norm() == 0) dict.fatal(dict.entry("normal"), "must not be the zero vector");
        normal_.normalize();
    }
    locations_ = readLocations<dim>(dict, "probeLocations", c);
    fields_ = dict.found("fields") ? dict.getWordList("fields") : std::vector<std::string>{"p"};
    for (const auto& f : fields_)
        if (f != "p" && f != "rho" && f != "U" && f != "pWall")
            dict.fatal(dict.entry("fields"), "unknown field '" + f + "'\nValid fields are: U p pWall rho");
    if (fields_.empty()) dict.fatal(dict.entry("fields"), "the list is empty: give at least one of U p pWall rho");
    offset_ = dict.getPositiveOrDefault("offset", c.settings.h, true);
    minFraction_ = dict.getPositiveOrDefault("minFluidFraction", 0.5, true);
    if (minFraction_ >= 1)
        dict.fatal(dict.entry("minFluidFraction"), "must lie in [0, 1): the fluid fraction is 1 inside the fluid, about 0.5 on its surface");
    warned_.assign(locations_.size(), false);
    for (const auto& f : fields_) {
        std::vector<std::string> comment;
        if (f == "pWall")
            comment = {"pWall [Pa]: boundary particles' pressure p_w + rho_w g . (x - x_w), brought hydrostatically to the "
                       "probe location x and Shepard-interpolated there"};
        else
            comment = {f + (f == "p" ? " [Pa]" : f == "rho" ? " [kg/m^3]" : " [m/s]") +
                       ": fluid particles, Shepard-interpolated at the sampling point (the probe, moved " +
                       "along the wall normal by the offset where it lies on a wall)"};
        files_.push_back(std::make_unique<SampleFile>(c.outputDir + "/" + f, locations_, comment));
    }
}

template <int dim>
void Probes<dim>::execute(const SolverView<dim>& v) {
    if (!interval_.due(v.time)) return;
    if (sampling_.empty()) {
        // Walls do not move: each probe's wall normal is found once.
        for (std::size_t i = 0; i < locations_.size(); ++i) {
            Vector<dim> n = sampler_.wallNormal(v, locations_[i]);
            if (n.squaredNorm() > 0 && normal_.squaredNorm() > 0) n = normal_;
            sampling_.push_back(locations_[i] + offset_ * n);
            std::cout << name_ << ": probe " << i << " samples the fluid at (";
            for (int d = 0; d < dim; ++d) std::cout << (d ? " " : "") << sampling_[i][d];
            std::cout << ")" << (n.squaredNorm() > 0 ? " (on a wall, moved along its normal)" : "") << "\n";
        }
    }
    // Fluid fields only where the sampling point is in the fluid (the
    // interpolation gives nan below minFluidFraction): a lone spray particle
    // within the support is not a pressure reading.
    for (std::size_t i = 0; i < locations_.size(); ++i) {
        if (warned_[i]) continue;
        const double alpha = sampler_.fluidFraction(v, sampling_[i]);
        if (alpha > 0 && alpha >= minFraction_) continue;
        if (alpha > 0)
            std::cout << name_ << ": probe " << i << " has a fluid fraction of " << alpha << " < minFluidFraction "
                      << minFraction_ << " at t = " << v.time << " s: it writes nan there while it is so (said once)\n";
        else
            std::cout << name_ << ": probe " << i << " has no fluid within its support at t = " << v.time
                      << " s: it writes nan there (said once)\n";
        warned_[i] = true;
    }
    const auto& P = v.particles;
    for (std::size_t k = 0; k < fields_.size(); ++k) {
        SampleFile& file = *files_[k];
        const std::string& f = fields_[k];
        file.beginRow(v.time);
        for (std::size_t i = 0; i < locations_.size(); ++i) {
            if (f == "U")
                file.add<dim>(sampler_.template interpolate<Vector<dim>>(
                    v, sampling_[i], fluid, [&](std::size_t b) { return P.u[b]; }, minFraction_));
            else if (f == "rho")
                file.add(sampler_.template interpolate<double>(
                    v, sampling_[i], fluid, [&](std::size_t b) { return P.rho[b]; }, minFraction_));
            else if (f == "p")
                file.add(sampler_.template interpolate<double>(
                    v, sampling_[i], fluid, [&](std::size_t b) { return v.p[b]; }, minFraction_));
            else
                file.add(sampler_.template interpolate<double>(v, locations_[i], boundary, [&](std::size_t b) {
                    return v.p[b] + P.rho[b] * v.settings.g.dot(locations_[i] - P.x[b]);
                }));
        }
        file.endRow();
    }
}

template class Probes<2>;
template class Probes<3>;

namespace {

const RegisterFunctionObject<Probes> registration("probes");

}  // namespace

}  // namespace msph
