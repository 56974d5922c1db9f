// msphToVTK: one VTU per time directory under VTK/, and VTK/<case>.vtu.series
// for ParaView (OpenFOAM's foamToVTK, for particles).
//   -latestTime        only the last time
//   -time 0.1          one time, or a list/range: '0.1,0.2' or '0.05:0.15'
//   -fields '(U p)'    only these fields (positions are always written)
#include "core/Application.hpp"
#include "core/Dictionary.hpp"
#include "core/FieldIO.hpp"
#include "core/Libraries.hpp"
#include "core/Time.hpp"
#include "vtk/VtuWriter.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

namespace fs = std::filesystem;

namespace msph {
namespace {

int convert(const Arguments& args) {
    const auto all = Time::timeDirectories(args.caseDir);
    if (all.empty()) throw FatalError(args.caseDir + ": no time directories with particles/ to convert");
    const auto times = selectTimes(all, args);

    std::set<std::string> only;
    if (args.has("fields")) {
        const Dictionary d = Dictionary::parse("fields " + args.get<std::string>("fields") + ";", "-fields");
        for (const auto& f : d.getWordList("fields")) only.insert(f);
    }
    const std::string caseName = fs::absolute(args.caseDir).lexically_normal().filename().string().empty()
                                     ? fs::absolute(args.caseDir).lexically_normal().parent_path().filename().string()
                                     : fs::absolute(args.caseDir).lexically_normal().filename().string();
    const fs::path vtkDir = fs::path(args.caseDir) / "VTK";
    fs::create_directories(vtkDir);
    auto vtuName = [&](std::size_t index) { return caseName + "_" + std::to_string(index) + ".vtu"; };

    for (const std::string& t : times) {
        const std::size_t index = static_cast<std::size_t>(std::find(all.begin(), all.end(), t) - all.begin());
        const fs::path dir = fs::path(args.caseDir) / t / "particles";
        const FieldData x = readField((dir / "positions").string());
        const std::size_t n = x.count();
        std::vector<double> points(3 * n, 0.0);
        for (std::size_t i = 0; i < n; ++i)
            for (int d = 0; d < x.components; ++d) points[3 * i + d] = x.values[i * x.components + d];
        std::vector<PointArray> arrays;
        std::vector<std::string> names;
        for (const auto& f : fs::directory_iterator(dir)) names.push_back(f.path().filename().string());
        std::sort(names.begin(), names.end());
        for (const std::string& name : names) {
            if (name == "positions" || (!only.empty() && !only.count(name))) continue;
            FieldData f = readField((dir / name).string());
            if (f.count() != n)
                throw FatalError((dir / name).string() + ": has " + std::to_string(f.count()) +
                                 " values, positions has " + std::to_string(n));
            PointArray a;
            a.name = name;
            a.components = f.components == 2 ? 3 : f.components;  // ParaView wants 3-vectors
            a.values.assign(n * a.components, 0.0);
            for (std::size_t i = 0; i < n; ++i)
                for (int c = 0; c < f.components; ++c)
                    a.values[i * a.components + c] =
                        f.labels.empty() ? f.values[i * f.components + c] : static_cast<double>(f.labels[i]);
            arrays.push_back(std::move(a));
        }
        for (const std::string& name : only)
            if (!fs::exists(dir / name)) throw FatalError("command line: -fields: time " + t + " has no field '" + name + "'");
        writeVtu((vtkDir / vtuName(index)).string(), points, arrays);
        std::cout << "Time " << t << ": " << n << " points -> VTK/" << vtuName(index) << "\n";
    }

    // The series lists every time that has a VTU, whichever run wrote it.
    std::vector<std::pair<std::string, double>> series;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (fs::exists(vtkDir / vtuName(i))) series.emplace_back(vtuName(i), std::strtod(all[i].c_str(), nullptr));
    writeSeries((vtkDir / (caseName + ".vtu.series")).string(), series);
    std::cout << "Series: VTK/" << caseName << ".vtu.series (" << series.size() << " times)" << std::endl;
    return 0;
}

}  // namespace
}  // namespace msph

int main(int argc, char** argv) {
    msph::Application app("msphToVTK", "Writes VTK/<case>_<index>.vtu for each time and VTK/<case>.vtu.series.");
    app.addTimeOptions();
    app.addOptions()("fields", boost::program_options::value<std::string>(), "only these fields, e.g. '(U p)'");
    return app.run([&] {
        msph::Arguments args;
        if (!app.parse(argc, argv, args)) return 0;
        const std::string control = args.path("system/controlDict");
        if (fs::exists(control)) msph::loadLibraries(msph::Dictionary::read(control));
        app.banner(args);
        return msph::convert(args);
    });
}
