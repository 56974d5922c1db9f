// mSPH: simulated time and write control (system/controlDict).
//
//   startFrom      startTime | latestTime;
//   startTime      0;
//   endTime        0.2;
//   stopAt         endTime | writeNow | noWriteNow | nextWrite;
//   writeInterval  0.01;        // simulated seconds
// endTime, writeInterval and stopAt are re-read while msphFoam runs
// (OpenFOAM's runTimeModifiable): edit the file to stop or extend a run.
//   writeFormat    ascii | binary;
//   writePrecision 8;
//   timePrecision  6;           // significant digits of time-directory names
#pragma once

#include "core/Dictionary.hpp"

#include <string>
#include <vector>

namespace msph {

class Time {
public:
    //- Where a run starts: startFrom's choice, or startTime whatever startFrom says
    //  (a pre-processor, as OpenFOAM's blockMesh, writes the start time).
    enum class Start { fromControlDict, atStartTime };
    Time(const Dictionary& controlDict, const std::string& caseDir, Start start = Start::fromControlDict);

    //- Numeric time directories of a case holding particles/, ascending.
    static std::vector<std::string> timeDirectories(const std::string& caseDir);

    double startTime() const { return startTime_; }
    double endTime() const { return endTime_; }
    double writeInterval() const { return writeInterval_; }
    enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
    StopAt stopAt() const { return stopAt_; }
    //- Takes endTime, writeInterval and stopAt from a re-read controlDict;
    //  an error (FatalError) leaves the settings as they were.
    void modify(const Dictionary& controlDict);
    bool binary() const { return binary_; }
    int writePrecision() const { return writePrecision_; }
    const std::string& startName() const { return startName_; }

    //- The first write time strictly after t.
    double nextWriteTime(double t) const;
    std::string timeName(double t) const;
    int timePrecision() const { return timePrecision_; }
    //- One more digit in time names (up to 17); false when already at 17.
    bool increasePrecision() { return timePrecision_ < 17 && ++timePrecision_; }

private:
    double startTime_ = 0, endTime_ = 0, writeInterval_ = 0;
    StopAt stopAt_ = StopAt::endTime;
    bool binary_ = false;
    int writePrecision_ = 8, timePrecision_ = 6;
    std::string startName_;
};

}  // namespace msph
