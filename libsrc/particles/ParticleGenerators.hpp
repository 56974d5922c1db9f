// mSPH: the shapes blockParticles fills.
//
// Fluid blocks are lattices with particles at (i + 1/2) dx from the box faces.
// Walls are boxes whose inner faces are the wall faces: `layers` layers of
// boundary particles outside each closed face, the first one dx/2 beyond the
// face (NUMERICS.md), corners filled, no duplicates. Layouts:
//   lattice    layer l at (l + 1/2) dx from the face, spacing dx
//   staggered  layer l at (1 + l) dx/2 from the face, every other layer
//              shifted by dx/2 along the wall (SPHysics); twice as dense,
//              so each particle carries half the mass.
// Solid boxes (obstacles) are the other way round: the box is the body, its
// outer faces the wall faces, filled on the lattice `layers` deep.
#pragma once

#include "particles/Vector.hpp"

#include <array>
#include <string>
#include <vector>

namespace msph {

enum class WallLayout { lattice, staggered };

template <int dim>
std::vector<Vector<dim>> fillBox(const Vector<dim>& min, const Vector<dim>& max, double dx);

//- open[2k] / open[2k+1]: the min / max face normal to axis k has no wall.
template <int dim>
std::vector<Vector<dim>> wallBox(const Vector<dim>& min, const Vector<dim>& max, double dx, int layers,
                                 WallLayout layout, const std::array<bool, 2 * dim>& open);

//- A solid body (an obstacle): its outer faces are the wall faces, its
//  boundary particles a lattice of spacing dx centred in it (its outer rows
//  dx/2 to dx inside the faces), those less than `layers` dx below a closed
//  face (all of them where the box is thinner).
template <int dim>
std::vector<Vector<dim>> solidBox(const Vector<dim>& min, const Vector<dim>& max, double dx, int layers,
                                  const std::array<bool, 2 * dim>& open);

//- Whether a fluid particle at x is cleared by the solid box [min, max]:
//  inside it or less than dx/2 from it, so that fluid sits at least dx/2 off
//  its faces, as it does off a tank's.
template <int dim>
bool clearedBySolid(const Vector<dim>& x, const Vector<dim>& min, const Vector<dim>& max, double dx) {
    for (int d = 0; d < dim; ++d)
        if (x[d] <= min[d] - (0.5 - 1e-9) * dx || x[d] >= max[d] + (0.5 - 1e-9) * dx) return false;
    return true;
}

//- Mass of a wall particle relative to rho0 dx^dim.
inline double wallMassFactor(WallLayout layout) { return layout == WallLayout::staggered ? 0.5 : 1.0; }

//- Face names: xMin xMax yMin yMax (zMin zMax); index 2k + (max ? 1 : 0).
int faceIndex(const std::string& name, int dim);

}  // namespace msph
