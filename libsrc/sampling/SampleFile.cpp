#include "sampling/SampleFile.hpp"

#include "core/Error.hpp"

#include <cstdio>
#include <filesystem>

namespace msph {

namespace {
std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}
}  // namespace

void SeriesFile::open(const std::string& path, const std::vector<std::string>& header) {
    path_ = path;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    out_.open(path);
    if (!out_) fatalIO(path, "cannot open for writing");
    for (const auto& line : header) out_ << line << "\n";
}

void SeriesFile::endRow() {
    out_ << "\n" << std::flush;
    if (!out_) fatalIO(path_, "write failed (disk full?)");
}

template <int dim>
SampleFile::SampleFile(const std::string& path, const std::vector<Vector<dim>>& points,
                       const std::vector<std::string>& comment) {
    std::vector<std::string> header;
    for (const auto& c : comment) header.push_back("# " + c);
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::string line = "# Probe " + std::to_string(i) + " (";
        for (int d = 0; d < dim; ++d) line += (d ? " " : "") + number(points[i][d]);
        header.push_back(line + ")");
    }
    char buf[32];
    std::string probes = "#" + std::string(8, ' ') + "Probe";
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::snprintf(buf, sizeof buf, " %17zu", i);
        probes += buf;
    }
    header.push_back(probes);
    header.push_back("#" + std::string(9, ' ') + "Time");
    file_.open(path, header);
}

void SampleFile::beginRow(double time) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%-14.10g", time);
    file_.out() << buf;
}

void SampleFile::add(double value) { file_.out() << " " << (std::isnan(value) ? std::string("nan") : number(value)); }

template <int dim>
void SampleFile::add(const Vector<dim>& value) {
    auto& out = file_.out();
    out << " (";
    for (int d = 0; d < dim; ++d) out << (d ? " " : "") << (std::isnan(value[d]) ? std::string("nan") : number(value[d]));
    out << ")";
}

void SampleFile::endRow() { file_.endRow(); }

template SampleFile::SampleFile(const std::string&, const std::vector<Vector<2>>&, const std::vector<std::string>&);
template SampleFile::SampleFile(const std::string&, const std::vector<Vector<3>>&, const std::vector<std::string>&);
template void SampleFile::add<2>(const Vector<2>&);
template void SampleFile::add<3>(const Vector<3>&);

}  // namespace msph
