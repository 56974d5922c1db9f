// Run-time selection tables, loading libraries by name, and Time.
#include "TestFiles.hpp"
#include "core/Libraries.hpp"
#include "core/Registry.hpp"
#include "core/Time.hpp"
#include "particles/SphModels.hpp"

#include <gtest/gtest.h>

using namespace msph;
using msph::test::errorOf;
using msph::test::firstLine;

namespace {
struct Shape {
    virtual ~Shape() = default;
    virtual double area() const = 0;
};
struct Square : Shape {
    double side;
    explicit Square(const Dictionary& d) : side(d.get<double>("side")) {}
    double area() const override { return side * side; }
};
using ShapeFactory = std::function<std::unique_ptr<Shape>(const Dictionary&)>;
Registry<ShapeFactory>& shapes() {
    static Registry<ShapeFactory> r("shapes");
    return r;
}
const Registrar<ShapeFactory> square(shapes(), "square", [](const Dictionary& d) { return std::make_unique<Square>(d); });
const Registrar<ShapeFactory> circle(shapes(), "circle", [](const Dictionary&) { return std::unique_ptr<Shape>(); });
}  // namespace

TEST(Registry, SelectsByName) {
    const Dictionary d = Dictionary::parse("type square;\nside 3;\n", "dict");
    EXPECT_DOUBLE_EQ(shapes().lookup(d, "type")(d)->area(), 9.0);
    EXPECT_EQ(shapes().names(), (std::vector<std::string>{"circle", "square"}));
}

TEST(Registry, UnknownNameListsValidOnes) {
    const Dictionary d = Dictionary::parse("\ntype hexagon;\n", "constant/shapeDict");
    const std::string e = errorOf([&] { shapes().lookup(d, "type"); });
    EXPECT_EQ(firstLine(e), "constant/shapeDict:2: type: unknown shape 'hexagon'");
    EXPECT_NE(e.find("Valid shapes are: circle square"), std::string::npos) << e;
}

TEST(Registry, DuplicateNameIsAnError) {
    EXPECT_NE(errorOf([] { shapes().add("square", nullptr); }).find("duplicate registration of 'square'"),
              std::string::npos);
}

TEST(Libraries, LoadsAUserLibraryFromLdLibraryPath) {
    const Dictionary d = Dictionary::parse("libs (msphTestUserModel);", "system/controlDict");
    EXPECT_EQ(FunctionObject<2>::table().find("particleCounter"), nullptr);
    loadLibraries(d);
    EXPECT_NE(FunctionObject<2>::table().find("particleCounter"), nullptr);
    EXPECT_NE(std::find(loadedLibraries().begin(), loadedLibraries().end(), "msphTestUserModel"),
              loadedLibraries().end());
}

TEST(Libraries, MissingLibraryNamesFileLineAndKey) {
    const Dictionary d = Dictionary::parse("\nlibs (msphNoSuchLibrary);", "system/controlDict");
    const std::string e = errorOf([&] { loadLibraries(d); });
    EXPECT_NE(firstLine(e).find("system/controlDict:2: libs: cannot load library 'msphNoSuchLibrary': "
                                "'libmsphNoSuchLibrary.so' not found in:"),
              std::string::npos)
        << e;
}

TEST(Time, WriteTimesAndNames) {
    test::TempDir dir;
    const Dictionary d = Dictionary::parse("endTime 0.2; writeInterval 0.01;", "controlDict");
    const Time t(d, dir.path());
    EXPECT_EQ(t.startName(), "0");
    EXPECT_DOUBLE_EQ(t.nextWriteTime(0), 0.01);
    EXPECT_NEAR(t.nextWriteTime(0.07), 0.08, 1e-15) << "a time that landed on a write time moves on";
    EXPECT_NEAR(t.nextWriteTime(0.0705), 0.08, 1e-15);
    EXPECT_EQ(t.timeName(0.07), "0.07");
    EXPECT_EQ(t.timeName(7 * 0.01), "0.07");
    EXPECT_FALSE(t.binary());
}

TEST(Time, LatestTimeAndErrors) {
    test::TempDir dir;
    dir.write("0/particles/x", "");
    dir.write("0.05/particles/x", "");
    dir.write("0.1/particles/x", "");
    dir.write("constant/x", "");
    EXPECT_EQ(Time::timeDirectories(dir.path()), (std::vector<std::string>{"0", "0.05", "0.1"}));
    const Time t(Dictionary::parse("startFrom latestTime; endTime 1; writeInterval 0.1;", "c"), dir.path());
    EXPECT_EQ(t.startName(), "0.1");
    EXPECT_DOUBLE_EQ(t.startTime(), 0.1);
    EXPECT_EQ(firstLine(errorOf([&] { Time(Dictionary::parse("endTime 1;\nwriteInterval 0;", "c"), dir.path()); })),
              "c:2: writeInterval: must be positive, found 0");
    EXPECT_EQ(firstLine(errorOf([&] { Time(Dictionary::parse("endTime 1; writeInterval 1; startFrom now;", "c"), dir.path()); })),
              "c:1: startFrom: expected startTime or latestTime, found 'now'");
}
