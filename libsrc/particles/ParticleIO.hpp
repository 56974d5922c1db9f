// mSPH: time directories. <case>/<time>/particles/{positions,U,rho,p,mass,type,id}
// hold the whole state needed to restart, in id order; <case>/<time>/uniform/time
// holds the time, the step counter, the last deltaT and the dimension.
// A time directory is written under a temporary name and renamed, so it
// appears complete or not at all.
#pragma once

#include "particles/ParticleSet.hpp"

#include <string>
#include <vector>

namespace msph {

struct TimeState {
    double time = 0;
    long step = 0;
    double deltaT = 0;
};

//- The dimension recorded in <case>/<time>/uniform/time.
int readDimension(const std::string& caseDir, const std::string& timeName);

template <int dim>
void writeTimeDirectory(const std::string& caseDir, const std::string& timeName, const ParticleSet<dim>& particles,
                        const std::vector<double>& p, const TimeState& state, bool binary, int precision);

//- Reads positions, U, rho, mass, type, id; fills `p` when the file exists.
template <int dim>
ParticleSet<dim> readTimeDirectory(const std::string& caseDir, const std::string& timeName, TimeState& state,
                                   std::vector<double>* p = nullptr);

}  // namespace msph
