// mSPH: what every application shares: OpenFOAM-style arguments (-case DIR,
// -help, single dash), the banner, and the error handler that turns a
// FatalError into one clear message and a non-zero exit.
#pragma once

#include "core/Dictionary.hpp"

#include <boost/program_options.hpp>

#include <functional>
#include <string>
#include <vector>

namespace msph {

class Arguments {
public:
    std::string caseDir;
    boost::program_options::variables_map options;

    bool has(const std::string& name) const { return options.count(name) > 0; }
    template <class T> T get(const std::string& name) const { return options[name].as<T>(); }
    //- caseDir / relative
    std::string path(const std::string& relative) const;
};

//- The time directories (names, ascending) that -latestTime / -time select
//  from `all`: -time 't', 't1,t2' or a range 'a:b'; all without either.
std::vector<std::string> selectTimes(const std::vector<std::string>& all, const Arguments& args);

class Application {
public:
    Application(std::string name, std::string synopsis);

    //- Add application-specific options (beyond -case and -help).
    boost::program_options::options_description_easy_init addOptions() { return extra_.add_options(); }
    //- -latestTime and -time (for selectTimes).
    void addTimeOptions();

    //- Parse; on -help prints usage and returns false. A missing case
    //  directory or a bad option is a FatalError.
    bool parse(int argc, char** argv, Arguments& args);

    //- The banner: application, case, libraries loaded.
    void banner(const Arguments& args) const;

    //- Reads system/controlDict, loads its `libs`, prints the banner.
    Dictionary openCase(const Arguments& args) const;

    //- Runs body, printing a FatalError as "<app>: error: <message>" on
    //  stderr and returning 1; never lets an exception escape.
    int run(const std::function<int()>& body) const;

    const std::string& name() const { return name_; }

    //- GCC's OpenMP spins up to 300000 times at every barrier before it
    //  sleeps: on a machine busy with other work two threads then run a small
    //  case 4x slower than one (measured: README, Speed). Unless the user set
    //  OMP_WAIT_POLICY or GOMP_SPINCOUNT, re-executes the program with
    //  GOMP_SPINCOUNT=1000 (read only when the OpenMP runtime loads), which
    //  keeps the idle speed. Call first thing in main.
    static void tuneOpenMP(char** argv);

private:
    std::string name_, synopsis_;
    boost::program_options::options_description extra_{"Options"};
};

}  // namespace msph
