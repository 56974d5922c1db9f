#include "core/Time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace msph {

namespace fs = std::filesystem;

namespace {
std::string formatTime(double t, int precision) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, std::abs(t) < 1e-14 ? 0.0 : t);
    return buf;
}
}  // namespace

std::vector<std::string> Time::timeDirectories(const std::string& caseDir) {
    std::vector<std::pair<double, std::string>> dirs;
    if (!fs::is_directory(caseDir)) return {};
    for (const auto& d : fs::directory_iterator(caseDir)) {
        if (!d.is_directory() || !fs::is_directory(d.path() / "particles")) continue;
        const std::string name = d.path().filename().string();
        char* end = nullptr;
        const double t = std::strtod(name.c_str(), &end);
        if (end && *end == '\0' && !name.empty()) dirs.emplace_back(t, name);
    }
    std::sort(dirs.begin(), dirs.end());
    std::vector<std::string> names;
    for (auto& [t, n] : dirs) names.push_back(n);
    return names;
}

Time::Time(const Dictionary& dict, const std::string& caseDir, Start start) {
    if (dict.found("timeFormat") && dict.get<std::string>("timeFormat") != "general")
        dict.fatal(dict.entry("timeFormat"), "expected general, found '" + dict.get<std::string>("timeFormat") + "'");
    timePrecision_ = dict.getOrDefault<int>("timePrecision", 6);
    if (timePrecision_ < 1 || timePrecision_ > 17) dict.fatal(dict.entry("timePrecision"), "expected 1 to 17");
    const std::string startFrom = dict.getOrDefault<std::string>("startFrom", "startTime");
    if (startFrom != "startTime" && startFrom != "latestTime")
        dict.fatal(dict.entry("startFrom"), "expected startTime or latestTime, found '" + startFrom + "'");
    if (startFrom == "startTime" || start == Start::atStartTime) {
        startTime_ = dict.getOrDefault<double>("startTime", 0.0);
        startName_ = timeName(startTime_);
    } else if (startFrom == "latestTime") {
        const auto dirs = timeDirectories(caseDir);
        if (dirs.empty()) dict.fatal(dict.entry("startFrom"), "latestTime: the case has no time directory with particles/");
        startName_ = dirs.back();
        startTime_ = std::strtod(startName_.c_str(), nullptr);
    }
    if (dict.found("writeControl") && dict.get<std::string>("writeControl") != "adjustableRunTime" &&
        dict.get<std::string>("writeControl") != "runTime")
        dict.fatal(dict.entry("writeControl"), "expected adjustableRunTime (write times in simulated seconds), found '" +
                                                   dict.get<std::string>("writeControl") + "'");
    modify(dict);  // first: it checks every keyword
    if (endTime_ < startTime_) dict.fatal(dict.entry("endTime"), "endTime is before the start time");
    const std::string format = dict.getOrDefault<std::string>("writeFormat", "ascii");
    if (format != "ascii" && format != "binary")
        dict.fatal(dict.entry("writeFormat"), "expected ascii or binary, found '" + format + "'");
    binary_ = format == "binary";
    writePrecision_ = dict.getOrDefault<int>("writePrecision", 8);
    if (writePrecision_ < 1 || writePrecision_ > 17) dict.fatal(dict.entry("writePrecision"), "expected 1 to 17");
}

void Time::modify(const Dictionary& dict) {
    dict.checkKeys({"application", "startFrom", "startTime", "stopAt", "endTime", "writeControl",
                    "writeInterval", "writeFormat", "writePrecision", "timePrecision", "libs", "logInterval",
                    "timeFormat"});
    // all read before any is taken: an error changes nothing
    const std::string stop = dict.getOrDefault<std::string>("stopAt", "endTime");
    StopAt stopAt = StopAt::endTime;
    if (stop == "writeNow") stopAt = StopAt::writeNow;
    else if (stop == "noWriteNow") stopAt = StopAt::noWriteNow;
    else if (stop == "nextWrite") stopAt = StopAt::nextWrite;
    else if (stop != "endTime")
        dict.fatal(dict.entry("stopAt"), "expected endTime, writeNow, noWriteNow or nextWrite, found '" + stop + "'");
    const double endTime = dict.get<double>("endTime");
    const double writeInterval = dict.getPositive("writeInterval");
    stopAt_ = stopAt;
    endTime_ = endTime;
    writeInterval_ = writeInterval;
}

double Time::nextWriteTime(double t) const {
    // Write times are startTime-independent multiples of the interval, as in
    // OpenFOAM; the tolerance stops a time that landed on one from repeating it.
    const double k = std::floor(t / writeInterval_ + 1e-9) + 1;
    return k * writeInterval_;
}

std::string Time::timeName(double t) const { return formatTime(t, timePrecision_); }

}  // namespace msph
