#include "particles/ParticleIO.hpp"

#include "core/Dictionary.hpp"
#include "core/FieldIO.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>

namespace msph {

namespace fs = std::filesystem;

int readDimension(const std::string& caseDir, const std::string& timeName) {
    const Dictionary d = Dictionary::read((fs::path(caseDir) / timeName / "uniform" / "time").string());
    const int dim = d.get<int>("dimension");
    if (dim != 2 && dim != 3) d.fatal(d.entry("dimension"), "expected 2 or 3");
    return dim;
}

namespace {
const std::string writingSuffix = ".writing";
}

std::vector<std::string> removeInterruptedWrites(const std::string& caseDir) {
    std::vector<std::string> removed;
    if (!fs::is_directory(caseDir)) return removed;
    for (const auto& d : fs::directory_iterator(caseDir)) {
        const std::string name = d.path().filename().string();
        if (d.is_directory() && name.size() > 1 + writingSuffix.size() && name[0] == '.' &&
            name.ends_with(writingSuffix))
            removed.push_back(name);
    }
    std::sort(removed.begin(), removed.end());
    for (const std::string& name : removed) fs::remove_all(fs::path(caseDir) / name);
    return removed;
}

template <int dim>
void writeTimeDirectory(const std::string& caseDir, const std::string& timeName, const ParticleSet<dim>& ps,
                        const std::vector<double>& p, const TimeState& state, bool binary, int precision,
                        const CarriedState<dim>& carried) {
    const fs::path final = fs::path(caseDir) / timeName;
    const fs::path tmp = fs::path(caseDir) / ("." + timeName + writingSuffix);
    fs::remove_all(tmp);
    // a write that fails (a full disk) leaves no partial directory behind
    struct RemoveUnlessRenamed {
        fs::path path;
        bool renamed = false;
        ~RemoveUnlessRenamed() {
            std::error_code ignored;
            if (!renamed) fs::remove_all(path, ignored);
        }
    } guard{tmp};
    fs::create_directories(tmp / "particles");
    fs::create_directories(tmp / "uniform");

    const auto order = ps.idOrder();
    const std::size_t n = order.size();
    std::vector<double> vec(n * dim), scalar(n);
    std::vector<std::int64_t> label(n);
    const std::string vclass = dim == 2 ? "vector2DField" : "vectorField";
    const auto dir = (tmp / "particles").string() + "/";

    auto writeVector = [&](const std::vector<Vector<dim>>& f, const char* name) {
        for (std::size_t i = 0; i < n; ++i)
            for (int d = 0; d < dim; ++d) vec[i * dim + d] = f[order[i]][d];
        writeField(dir + name, name, vclass, vec.data(), n, dim, binary, precision);
    };
    auto writeScalar = [&](const std::vector<double>& f, const char* name) {
        for (std::size_t i = 0; i < n; ++i) scalar[i] = f[order[i]];
        writeField(dir + name, name, "scalarField", scalar.data(), n, 1, binary, precision);
    };
    writeVector(ps.x, "positions");
    writeVector(ps.u, "U");
    writeScalar(ps.rho, "rho");
    writeScalar(ps.m, "mass");
    if (p.size() == n) writeScalar(p, "p");
    for (std::size_t i = 0; i < n; ++i) label[i] = ps.type[order[i]];
    writeLabelField(dir + "type", "type", label.data(), n, binary);
    for (std::size_t i = 0; i < n; ++i) label[i] = ps.id[order[i]];
    writeLabelField(dir + "id", "id", label.data(), n, binary);

    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object time;\n}\n\n"
                  "value       %.17g;\nname        \"%s\";\nindex       %ld;\ndeltaT      %.17g;\ndimension   %d;\n",
                  state.time, timeName.c_str(), state.step, state.deltaT, dim);
    writeFileAtomic((tmp / "uniform" / "time").string(), buf);

    if (!carried.scheme.empty()) {  // at full precision: a restart continues bitwise
        const std::string cdir = (tmp / "uniform" / "timeScheme").string() + "/";
        fs::create_directories(cdir);
        std::string text = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object state;\n}\n\n"
                           "scheme      " + carried.scheme + ";\n";
        for (const auto& [name, value] : carried.values) {
            std::snprintf(buf, sizeof buf, "%-11s %.17g;\n", name.c_str(), value);
            text += buf;
        }
        writeFileAtomic(cdir + "state", text);
        for (const auto& [name, f] : carried.scalars) {
            for (std::size_t i = 0; i < n; ++i) scalar[i] = f[order[i]];
            writeField(cdir + name, name, "scalarField", scalar.data(), n, 1, binary, 17);
        }
        for (const auto& [name, f] : carried.vectors) {
            for (std::size_t i = 0; i < n; ++i)
                for (int d = 0; d < dim; ++d) vec[i * dim + d] = f[order[i]][d];
            writeField(cdir + name, name, vclass, vec.data(), n, dim, binary, 17);
        }
    }

    fs::remove_all(final);
    fs::rename(tmp, final);
    guard.renamed = true;
}

template <int dim>
ParticleSet<dim> readTimeDirectory(const std::string& caseDir, const std::string& timeName, TimeState& state,
                                   std::vector<double>* p) {
    const fs::path dir = fs::path(caseDir) / timeName;
    const std::string timeFile = (dir / "uniform" / "time").string();
    const Dictionary t = Dictionary::read(timeFile);
    if (t.get<int>("dimension") != dim)
        t.fatal(t.entry("dimension"), "expected " + std::to_string(dim) + ", found " + t.entry("dimension").valueText());
    state.time = t.get<double>("value");
    state.step = t.get<long>("index");
    state.deltaT = t.get<double>("deltaT");

    const std::string pdir = (dir / "particles").string() + "/";
    const FieldData x = readField(pdir + "positions");
    const std::size_t n = x.count();
    auto check = [&](const FieldData& f, const std::string& name, int components) {
        if (f.components != components)
            fatalInput(pdir + name, 1, "class", "expected " + std::to_string(components) + " components per value");
        if (f.count() != n)
            fatalInput(pdir + name, 0, "", "has " + std::to_string(f.count()) + " values, positions has " +
                                               std::to_string(n));
    };
    check(x, "positions", dim);
    const FieldData U = readField(pdir + "U");
    check(U, "U", dim);
    const FieldData rho = readField(pdir + "rho");
    check(rho, "rho", 1);
    const FieldData mass = readField(pdir + "mass");
    check(mass, "mass", 1);
    const FieldData type = readField(pdir + "type");
    check(type, "type", 1);
    const FieldData id = readField(pdir + "id");
    check(id, "id", 1);

    ParticleSet<dim> ps;
    ps.x.resize(n);
    ps.u.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < dim; ++d) {
            ps.x[i][d] = x.values[i * dim + d];
            ps.u[i][d] = U.values[i * dim + d];
        }
    ps.rho = rho.values;
    ps.m = mass.values;
    ps.type.assign(type.labels.begin(), type.labels.end());
    ps.id = id.labels;
    for (std::uint8_t ty : ps.type)
        if (ty > boundary) fatalInput(pdir + "type", 0, "", "unknown particle type " + std::to_string(ty));
    {  // ids are the particles' identity (output order, restarts): each once
        std::vector<std::size_t> byId(n);
        std::iota(byId.begin(), byId.end(), 0);
        std::sort(byId.begin(), byId.end(), [&](std::size_t a, std::size_t b) { return ps.id[a] < ps.id[b]; });
        for (std::size_t k = 1; k < n; ++k)
            if (ps.id[byId[k]] == ps.id[byId[k - 1]])
                fatalInput(pdir + "id", 0, "", "particle id " + std::to_string(ps.id[byId[k]]) + " appears twice (values " +
                                                   std::to_string(std::min(byId[k], byId[k - 1])) + " and " +
                                                   std::to_string(std::max(byId[k], byId[k - 1])) + ")");
    }
    if (p) {
        p->clear();
        if (fs::exists(pdir + "p")) {
            const FieldData pf = readField(pdir + "p");
            check(pf, "p", 1);
            *p = pf.values;
        }
    }
    return ps;
}

template <int dim>
CarriedState<dim> readCarriedState(const std::string& caseDir, const std::string& timeName, std::size_t particles) {
    CarriedState<dim> c;
    const std::string cdir = (fs::path(caseDir) / timeName / "uniform" / "timeScheme").string() + "/";
    if (!fs::exists(cdir + "state")) return c;
    const Dictionary d = Dictionary::read(cdir + "state");
    for (const Entry& e : d.entries()) {
        if (e.keyword == "FoamFile") continue;
        if (e.keyword == "scheme") c.scheme = d.get<std::string>("scheme");
        else c.values[e.keyword] = d.get<double>(e.keyword);
    }
    for (const auto& entry : fs::directory_iterator(cdir)) {
        const std::string name = entry.path().filename().string();
        if (name == "state") continue;
        const FieldData f = readField(entry.path().string());
        if (f.count() != particles)
            fatalInput(entry.path().string(), 0, "", "has " + std::to_string(f.count()) + " values for " +
                                                         std::to_string(particles) + " particles");
        if (f.components == 1) {
            c.scalars[name] = f.values;
        } else if (f.components == dim) {
            auto& v = c.vectors[name];
            v.resize(particles);
            for (std::size_t i = 0; i < particles; ++i)
                for (int k = 0; k < dim; ++k) v[i][k] = f.values[i * dim + k];
        } else {
            fatalInput(entry.path().string(), 1, "class", "expected a scalar or a " + std::to_string(dim) + "D vector field");
        }
    }
    return c;
}

template void writeTimeDirectory<2>(const std::string&, const std::string&, const ParticleSet<2>&,
                                    const std::vector<double>&, const TimeState&, bool, int, const CarriedState<2>&);
template void writeTimeDirectory<3>(const std::string&, const std::string&, const ParticleSet<3>&,
                                    const std::vector<double>&, const TimeState&, bool, int, const CarriedState<3>&);
template CarriedState<2> readCarriedState<2>(const std::string&, const std::string&, std::size_t);
template CarriedState<3> readCarriedState<3>(const std::string&, const std::string&, std::size_t);
template ParticleSet<2> readTimeDirectory<2>(const std::string&, const std::string&, TimeState&, std::vector<double>*);
template ParticleSet<3> readTimeDirectory<3>(const std::string&, const std::string&, TimeState&, std::vector<double>*);

}  // namespace msph
