#include "vtk/VtuWriter.hpp"

#include "core/Error.hpp"
#include "core/FieldIO.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstdio>

namespace msph {

void writeVtu(const std::string& path, const std::vector<double>& points, const std::vector<PointArray>& arrays) {
    const vtkIdType n = static_cast<vtkIdType>(points.size() / 3);
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i) pts->SetPoint(i, &points[3 * i]);

    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(n, n);
    for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);

    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(pts);
    grid->SetCells(VTK_VERTEX, cells);
    for (const PointArray& a : arrays) {
        vtkNew<vtkDoubleArray> arr;
        arr->SetName(a.name.c_str());
        arr->SetNumberOfComponents(a.components);
        arr->SetNumberOfTuples(n);
        for (vtkIdType i = 0; i < n; ++i) arr->SetTypedTuple(i, &a.values[static_cast<std::size_t>(i) * a.components]);
        grid->GetPointData()->AddArray(arr);
    }

    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    writer->EncodeAppendedDataOff();
    if (writer->Write() != 1) fatalIO(path, "VTK could not write this file");
}

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += ch;  // UTF-8 passes through
        }
    }
    return out + "\"";
}

void writeSeries(const std::string& path, const std::vector<std::pair<std::string, double>>& files) {
    std::string s = "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t i = 0; i < files.size(); ++i) {
        char time[32];
        std::snprintf(time, sizeof time, "%.17g", files[i].second);
        s += "    { \"name\" : " + jsonString(files[i].first) + ", \"time\" : " + time + " }" +
             (i + 1 < files.size() ? ",\n" : "\n");
    }
    s += "  ]\n}\n";
    writeFileAtomic(path, s);
}

}  // namespace msph
