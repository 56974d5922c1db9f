// Test helper for the solver tests: a case directory made ready to run.
#pragma once

#include "../core/TestFiles.hpp"
#include "core/Dictionary.hpp"
#include "core/Libraries.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace msph::test {

//- blockParticles run on the case in dir (its output in log.blockParticles, a failure
//  recorded), the libraries of its controlDict loaded; returns the controlDict.
inline Dictionary prepareCase(const TempDir& dir) {
    const std::string cmd = std::string(MSPH_BIN_DIR) + "/blockParticles -case " + dir.path() + " > " + dir.path("log.blockParticles");
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    const Dictionary controlDict = Dictionary::read(dir.path("system/controlDict"));
    loadLibraries(controlDict);
    return controlDict;
}

}  // namespace msph::test
