// mSPH: time directories. <case>/<time>/particles/{positions,U,rho,p,mass,type,id}
// hold the whole state needed to restart, in id order; <case>/<time>/uniform/time
// holds the time, the step counter, the last deltaT and the dimension.
// A time scheme that carries state from one step to the next (velocityVerlet's
// rates at step n) writes it to <case>/<time>/uniform/timeScheme/: a `state`
// dictionary (scheme name, scalars at 17 digits) and per-particle fields in
// id order, so a continued run is bitwise the uninterrupted one.
// A time directory is written under a temporary name and renamed, so it
// appears complete or not at all.
#pragma once

#include "particles/ParticleSet.hpp"

#include <map>
#include <string>
#include <vector>

namespace msph {

//- What a time scheme carries between steps, in the particles' storage order.
template <int dim>
struct CarriedState {
    std::string scheme;                                    // empty: nothing carried
    std::map<std::string, double> values;
    std::map<std::string, std::vector<double>> scalars;    // per particle
    std::map<std::string, std::vector<Vector<dim>>> vectors;
};

struct TimeState {
    double time = 0;
    long step = 0;
    double deltaT = 0;
};

//- The dimension recorded in <case>/<time>/uniform/time.
int readDimension(const std::string& caseDir, const std::string& timeName);

//- Removes the hidden <case>/.<time>.writing directories a killed run left
//  half-written (a time directory is written there and then renamed);
//  returns their names.
std::vector<std::string> removeInterruptedWrites(const std::string& caseDir);

template <int dim>
void writeTimeDirectory(const std::string& caseDir, const std::string& timeName, const ParticleSet<dim>& particles,
                        const std::vector<double>& p, const TimeState& state, bool binary, int precision,
                        const CarriedState<dim>& carried = {});

//- The carried state written with a time directory (in storage order: id
//  order, as readTimeDirectory returns the particles); empty scheme if none.
template <int dim>
CarriedState<dim> readCarriedState(const std::string& caseDir, const std::string& timeName, std::size_t particles);

//- Reads positions, U, rho, mass, type, id; fills `p` when the file exists.
template <int dim>
ParticleSet<dim> readTimeDirectory(const std::string& caseDir, const std::string& timeName, TimeState& state,
                                   std::vector<double>* p = nullptr);

}  // namespace msph
