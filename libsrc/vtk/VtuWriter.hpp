// mSPH: VTU files (VTK's XML writer, appended binary, zlib-compressed) and the
// ParaView `.series` file that lists them with their times.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace msph {

struct PointArray {
    std::string name;
    int components = 1;
    std::vector<double> values;  // components * points
};

//- points: 3 coordinates per point (z = 0 in 2D). Each point is a vertex cell.
void writeVtu(const std::string& path, const std::vector<double>& points, const std::vector<PointArray>& arrays);

//- files: (file name relative to the series file, time). The JSON that
//  ParaView reads: names escaped (a case may be called anything), times to 17 digits.
void writeSeries(const std::string& path, const std::vector<std::pair<std::string, double>>& files);

//- s as a JSON string literal, quotes included (RFC 8259: '"', '\' and control characters escaped).
std::string jsonString(const std::string& s);

}  // namespace msph
