// mSPH: an OpenFOAM-style probe file, postProcessing/<name>/<startTime>/<field>:
//   # Probe 0 (x y)
//   # Probe 1 (x y)
//   #        Probe         0         1
//   #         Time
//   0.001     value0    value1
// Vectors are written as (x y).
#pragma once

#include "particles/Vector.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace msph {

//- A time series under postProcessing/<name>/<startTime>/: `#` header lines,
//  then one row per sample; a failed write stops the run naming the file.
class SeriesFile {
public:
    //- Creates the directories and the file, and writes `header` (whole lines, without newlines).
    void open(const std::string& path, const std::vector<std::string>& header);
    std::ostream& out() { return out_; }
    //- Ends the row and flushes it, so that a killed run keeps every finished row.
    void endRow();

private:
    std::string path_;
    std::ofstream out_;
};

class SampleFile {
public:
    //- `comment`: lines written first (what is sampled, units, definitions).
    template <int dim>
    SampleFile(const std::string& path, const std::vector<Vector<dim>>& points, const std::vector<std::string>& comment);

    void beginRow(double time);
    void add(double value);
    template <int dim>
    void add(const Vector<dim>& value);
    void endRow();

private:
    SeriesFile file_;
};

}  // namespace msph
