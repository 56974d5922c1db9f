// The .series file ParaView reads is JSON: any case name must give valid JSON.
#include "../core/TestFiles.hpp"
#include "vtk/VtuWriter.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace msph {
namespace {

TEST(Series, NamesAreEscapedAsJsonStrings) {
    EXPECT_EQ(jsonString("damBreak2D_3.vtu"), "\"damBreak2D_3.vtu\"");
    EXPECT_EQ(jsonString("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(jsonString(std::string("tab\there\nnl") + '\x01'), "\"tab\\u0009here\\u000anl\\u0001\"");
    EXPECT_EQ(jsonString("d\xc3\xa9p\xc3\xb4t"), "\"d\xc3\xa9p\xc3\xb4t\"");  // UTF-8 as it is
}

TEST(Series, ListsEveryFileWithItsTimeToFullPrecision) {
    test::TempDir dir;
    const std::string path = dir.path("case.vtu.series");
    writeSeries(path, {{"my \"case\"_0.vtu", 0.0}, {"my \"case\"_1.vtu", 0.1 + 0.2}});
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    EXPECT_EQ(text.str(),
              "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n"
              "    { \"name\" : \"my \\\"case\\\"_0.vtu\", \"time\" : 0 },\n"
              "    { \"name\" : \"my \\\"case\\\"_1.vtu\", \"time\" : 0.30000000000000004 }\n  ]\n}\n");
}

}  // namespace
}  // namespace msph
