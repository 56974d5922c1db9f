// mSPH: what every model of a case needs to know, read once from the case
// (constant/physicalProperties, blockParticlesDict's dx, msphSchemes' kernel,
// smoothingLength, completenessCoeffs, momentumGradient, xsph), and the
// domain particles may not leave. Shared by msphFoam and probeSample.
#pragma once

#include "particles/SphModels.hpp"

#include <string>
#include <utility>

namespace msph {

template <int dim>
SphSettings<dim> readSphSettings(const std::string& caseDir, const Dictionary& schemes);

//- msphSchemes' `domain { min (..); max (..); }`, or by default (either
//  missing) the particles' bounding box grown by its own size each way.
template <int dim>
std::pair<Vector<dim>, Vector<dim>> caseDomain(const Dictionary& schemes, const ParticleSet<dim>& particles);

//- msphSchemes' `domain { leaving fail | escape; }`: whether a fluid particle
//  that leaves the domain is removed from the run (escape: spray over an open
//  tank's wall, an outflow; OpenFOAM's Lagrangian `escape` patch interaction,
//  DualSPHysics' excluded particles) instead of stopping it (fail, the default).
bool domainEscapes(const Dictionary& schemes);

}  // namespace msph
