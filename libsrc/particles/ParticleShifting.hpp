// mSPH: the particle-shifting family: interface and selector (msphCorrections
// registers the models). Not in the paper: an option, off by default.
//
//   system/msphSchemes:
//     particleShifting { type none | fickian; coefficient 2; freeSurface 1.5; correctFields yes; nearWalls yes; }
#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "particles/NeighbourList.hpp"
#include "particles/SphSettings.hpp"

#include <functional>
#include <memory>

namespace msph {

//- Moves fluid particles after each full step, a pass of its own on the new
//  state, to keep their distribution regular.
template <int dim>
class ParticleShifting {
public:
    virtual ~ParticleShifting() = default;
    //- Shifts the fluid particles after a step of length dt; returns how many
    //  fluid particles were found at a free surface (and left where they are).
    virtual long apply(ParticleSet<dim>& particles, const NeighbourList<dim>& neighbours, double dt) = 0;

    struct Coeffs {
        double coefficient;  // A in delta r = -A h |u| dt grad C
        double freeSurface;  // div r below which a particle is at a free surface
        bool correctFields;  // rho and u moved with the particle by their Taylor expansion (Lind et al. 2012)
        bool nearWalls;      // shift fluid within a boundary particle's support too (else it stays)
    };
    using Factory = std::function<std::unique_ptr<ParticleShifting>(const SphSettings<dim>&, const Coeffs&)>;
    //- Keyed by kernel.
    static Registry<Factory>& table();
    //- From msphSchemes' particleShifting { type none | fickian; coefficient 2;
    //  freeSurface 1.5 (2D) / 2.75 (3D); }: nullptr where there is none or `type none`.
    static std::unique_ptr<ParticleShifting> New(const SphSettings<dim>& settings, const Dictionary& schemes);
};

extern template class ParticleShifting<2>;
extern template class ParticleShifting<3>;

}  // namespace msph
