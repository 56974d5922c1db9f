#include "core/Application.hpp"

#include "core/Error.hpp"
#include "core/Libraries.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <sstream>
#include <iostream>

namespace msph {

void Application::tuneOpenMP(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
    setenv("GOMP_SPINCOUNT", "1000", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: go on with the runtime's defaults
}

namespace po = boost::program_options;
namespace fs = std::filesystem;

std::string Arguments::path(const std::string& relative) const { return (fs::path(caseDir) / relative).string(); }

Application::Application(std::string name, std::string synopsis)
    : name_(std::move(name)), synopsis_(std::move(synopsis)) {}

bool Application::parse(int argc, char** argv, Arguments& args) {
    po::options_description all("Options");
    all.add_options()("case", po::value<std::string>()->default_value("."), "case directory (default: .)")(
        "help", "print this usage and exit");
    all.add(extra_);
    try {
        // OpenFOAM spells options with a single dash: -case, -latestTime.
        const auto style = po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
        po::store(po::command_line_parser(argc, argv).options(all).style(style).run(), args.options);
        po::notify(args.options);
    } catch (const po::error& e) {
        throw FatalError("command line: " + std::string(e.what()) + " (try -help)");
    }
    if (args.has("help")) {
        std::cout << "Usage: " << name_ << " [OPTIONS]\n" << synopsis_ << "\n\n";
        for (const auto& opt : all.options()) {
            std::string fmt = opt->format_name();
            if (fmt.rfind("--", 0) == 0) fmt = fmt.substr(1);
            std::string param = opt->format_parameter();
            std::printf("  %-28s %s\n", (fmt + (param.empty() ? "" : " " + param)).c_str(), opt->description().c_str());
        }
        return false;
    }
    args.caseDir = args.options["case"].as<std::string>();
    if (!fs::is_directory(args.caseDir))
        throw FatalError("command line: -case: case directory '" + args.caseDir + "' does not exist");
    return true;
}

void Application::banner(const Arguments& args) const {
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
              << "  mSPH: weakly compressible SPH for violent free-surface flows\n"
              << "  Application : " << name_ << "\n"
              << "  Case        : " << fs::absolute(args.caseDir).lexically_normal().string() << "\n"
              << "  Libraries   :";
    if (loadedLibraries().empty()) std::cout << " (none)";
    for (const std::string& lib : loadedLibraries()) std::cout << ' ' << lib;
    std::cout << "\n\\*---------------------------------------------------------------------------*/\n" << std::flush;
}

Dictionary Application::openCase(const Arguments& args) const {
    Dictionary controlDict = Dictionary::read(args.path("system/controlDict"));
    loadLibraries(controlDict);
    banner(args);
    return controlDict;
}

int Application::run(const std::function<int()>& body) const {
    auto report = [&](const std::exception& e, int status) {
        std::cout << std::flush;
        std::cerr << name_ << ": error: " << e.what() << std::endl;
        return status;
    };
    try {
        return body();
    } catch (const FatalError& e) {
        return report(e, e.status());
    } catch (const std::filesystem::filesystem_error& e) {  // a directory that cannot be made or renamed
        // The path first, as every error names its file: "PATH: cannot create directories: Permission denied"
        // rather than the library's "filesystem error: cannot create directories: Permission denied [PATH]".
        const std::string prefix = "filesystem error: ", cause = e.code().message();
        std::string what = e.what();
        if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
        if (const auto k = what.find(": " + cause); k != std::string::npos) what.resize(k);
        std::string message = e.path1().string() + ": " + what + ": " + cause;
        if (!e.path2().empty()) message += " (to " + e.path2().string() + ")";
        return report(std::runtime_error(message), FatalError::ioFailure);
    } catch (const std::exception& e) {
        return report(e, FatalError::inputError);
    }
}

std::vector<std::string> selectTimes(const std::vector<std::string>& all, const Arguments& args) {
    if (all.empty()) throw FatalError(args.caseDir + ": no time directories with particles/");
    if (args.has("latestTime")) return {all.back()};
    if (!args.has("time")) return all;
    const std::string spec = args.get<std::string>("time");
    std::vector<std::string> out;
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const auto colon = item.find(':');
        char* end = nullptr;
        if (colon == std::string::npos) {
            const double t = std::strtod(item.c_str(), &end);
            if (*end) throw FatalError("command line: -time: expected a time or a range a:b, found '" + item + "'");
            bool found = false;
            for (const auto& name : all)
                if (std::abs(std::strtod(name.c_str(), nullptr) - t) <= 1e-9 * std::max(1.0, std::abs(t))) {
                    out.push_back(name);
                    found = true;
                }
            if (!found) throw FatalError("command line: -time: the case has no time directory " + item);
        } else {
            const double lo = std::strtod(item.substr(0, colon).c_str(), nullptr);
            const double hi = std::strtod(item.substr(colon + 1).c_str(), nullptr);
            for (const auto& name : all) {
                const double t = std::strtod(name.c_str(), nullptr);
                if (t >= lo - 1e-12 && t <= hi + 1e-12) out.push_back(name);
            }
        }
    }
    return out;
}

void Application::addTimeOptions() {
    addOptions()("latestTime", "only the latest time")(
        "time", boost::program_options::value<std::string>(), "times: 't', 't1,t2' or a range 'a:b'");
}

}  // namespace msph
