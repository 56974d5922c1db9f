// mSPH: the model families a case selects by name, and what they exchange.
//
// Each family has its own header with its interface and run-time selector;
// the selection tables of kernels, density filters, boundary models and
// function objects live once in msphParticles, the interaction passes' in
// msphInteraction. Model libraries (msphKernels, msphCorrections,
// msphBoundaries, msphSampling, or a user's) register their types when a
// case loads them. This header gathers the families for model code.
#pragma once

#include "particles/BoundaryModel.hpp"
#include "particles/DensityFilter.hpp"
#include "particles/FunctionObject.hpp"
#include "particles/ParticleShifting.hpp"
#include "particles/SmoothingKernel.hpp"
#include "particles/SphSettings.hpp"
