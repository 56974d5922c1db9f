// mSPH: cell-linked neighbour search with a skin.
//
// Cells are cubes of side `cellSize` = kernel support + skin over the bounding
// box of the particles at build time. Each particle remembers the cell it was
// binned in, so between rebuilds (while no particle has moved more than
// skin/2) the 3^dim cells around that cell still hold every neighbour within
// the support. Iteration visits cells in a fixed order: results do not depend
// on thread count or schedule.
//
// Cells are numbered with the axis of most cells slowest: a slab (the cells
// that share that axis' coordinate) is a contiguous range of the cell order,
// and the longest axis gives the most slabs to share among threads (see
// NeighbourList::forEachOwner). Within a slab the other axes run as usual,
// the lowest fastest.
#pragma once

#include "core/Error.hpp"
#include "particles/Vector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

namespace msph {

template <int dim>
class CellList {
public:
    //- Bin positions into cells of side cellSize. Throws if the bounding box
    //  would need an absurd number of cells (particles flying off). Within a
    //  cell, particles are ordered by `key` where one is given (the persistent
    //  id: the order is then a function of the positions alone, so a restart
    //  reproduces it), else kept in their current order.
    void build(const std::vector<Vector<dim>>& x, double cellSize, const std::vector<std::int64_t>* key = nullptr) {
        const std::size_t n = x.size();
        cellSize_ = cellSize;
        Vector<dim> lo = Vector<dim>::Constant(0), hi = Vector<dim>::Constant(0);
        if (n) lo = hi = x[0];
        for (const auto& xa : x) {
            lo = lo.cwiseMin(xa);
            hi = hi.cwiseMax(xa);
        }
        origin_ = lo;
        double cells = 1;
        for (int d = 0; d < dim; ++d) {
            dims_[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) / cellSize)) + 1;
            cells *= static_cast<double>(dims_[d]);
        }
        // axes_[0] fastest ... axes_[dim - 1] slowest: the axis of most cells
        // (the first of equals) last, the others in their order
        const int slow = static_cast<int>(std::max_element(dims_.begin(), dims_.end()) - dims_.begin());
        for (int d = 0, k = 0; d < dim; ++d)
            if (d != slow) axes_[k++] = d;
        axes_[dim - 1] = slow;
        if (!std::isfinite(cells) || cells > 2e8)
            fatalCode("cell list would need " + std::to_string(cells) + " cells: particles have spread far apart");
        const std::size_t nCells = static_cast<std::size_t>(cells);
        cellOf_.resize(n);
        cellStart_.assign(nCells + 1, 0);
        for (std::size_t a = 0; a < n; ++a) {
            cellOf_[a] = linearIndex(cellCoords(x[a]));
            ++cellStart_[cellOf_[a] + 1];
        }
        std::partial_sum(cellStart_.begin(), cellStart_.end(), cellStart_.begin());
        std::vector<std::size_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        sorted_.resize(n);
        for (std::size_t a = 0; a < n; ++a) sorted_[fill[cellOf_[a]]++] = a;
        if (key) {
#pragma omp parallel for schedule(dynamic, 256)
            for (std::size_t c = 0; c < nCells; ++c)
                if (cellStart_[c + 1] - cellStart_[c] > 1)
                    std::sort(sorted_.begin() + cellStart_[c], sorted_.begin() + cellStart_[c + 1],
                              [key](std::size_t a, std::size_t b) { return (*key)[a] < (*key)[b]; });
        }
    }

    //- Particle indices in cell order (for re-sorting particle storage).
    const std::vector<std::size_t>& cellOrder() const { return sorted_; }

    //- After the caller has permuted its particles by cellOrder().
    void particlesWereSorted() {
        std::vector<std::size_t> cellOf(cellOf_.size());
        for (std::size_t i = 0; i < sorted_.size(); ++i) cellOf[i] = cellOf_[sorted_[i]];
        cellOf_.swap(cellOf);
        std::iota(sorted_.begin(), sorted_.end(), 0);
    }

    //- Call f(b) for every particle b binned in the 3^dim cells around the
    //  cell particle a was binned in (a itself included). Caller tests r.
    template <class F>
    void forEachCandidate(std::size_t a, F&& f) const {
        forEachAround(coordsOf(cellOf_[a]), f);
    }

    //- As above, around an arbitrary point.
    template <class F>
    void forEachCandidateNear(const Vector<dim>& p, F&& f) const {
        forEachAround(cellCoords(p), f);
    }

    double cellSize() const { return cellSize_; }
    //- The lowest corner of the particles binned at the build.
    const Vector<dim>& origin() const { return origin_; }

    //- The cell particle a was binned in (cells are numbered in iteration
    //  order: forEachCandidate visits them in increasing number).
    std::size_t cellOf(std::size_t a) const { return cellOf_[a]; }

    //- Slabs: the cells that share the slowest axis' coordinate. Particles
    //  binned in 3^dim neighbouring cells lie in the same or adjacent slabs.
    std::size_t slabs() const { return static_cast<std::size_t>(dims_[axes_[dim - 1]]); }
    std::size_t slabOf(std::size_t a) const { return cellOf_[a] / cellsPerSlab(); }
    //- Call f(a) for every particle binned in slab s, in cell order.
    template <class F>
    void forEachInSlab(std::size_t s, F&& f) const {
        const std::size_t perSlab = cellsPerSlab();
        for (std::size_t k = cellStart_[s * perSlab], end = cellStart_[(s + 1) * perSlab]; k < end; ++k) f(sorted_[k]);
    }

private:
    using Coords = std::array<std::int64_t, dim>;

    std::size_t cellsPerSlab() const { return (cellStart_.size() - 1) / slabs(); }

    Coords cellCoords(const Vector<dim>& p) const {
        Coords c;
        for (int d = 0; d < dim; ++d) {
            const auto k = static_cast<std::int64_t>(std::floor((p[d] - origin_[d]) / cellSize_));
            c[d] = std::clamp<std::int64_t>(k, 0, dims_[d] - 1);
        }
        return c;
    }
    std::size_t linearIndex(const Coords& c) const {
        std::size_t i = 0;
        for (int k = dim - 1; k >= 0; --k) i = i * dims_[axes_[k]] + c[axes_[k]];
        return i;
    }
    Coords coordsOf(std::size_t i) const {
        Coords c;
        for (int k = 0; k < dim; ++k) {
            c[axes_[k]] = static_cast<std::int64_t>(i % dims_[axes_[k]]);
            i /= dims_[axes_[k]];
        }
        return c;
    }

    template <class F>
    void forEachAround(const Coords& c, F& f) const {
        // bounds along axes_[0] (fastest), axes_[1], axes_[2]
        std::int64_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, n[3] = {1, 1, 1};
        for (int k = 0; k < dim; ++k) {
            const int d = axes_[k];
            lo[k] = std::max<std::int64_t>(c[d] - 1, 0);
            hi[k] = std::min<std::int64_t>(c[d] + 1, dims_[d] - 1);
            n[k] = dims_[d];
        }
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
            for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
                // cells along the fastest axis are consecutive: one contiguous range per row
                const std::size_t row = static_cast<std::size_t>(k * n[1] + j);
                const std::size_t first = row * n[0] + lo[0], last = row * n[0] + hi[0];
                for (std::size_t s = cellStart_[first]; s < cellStart_[last + 1]; ++s) f(sorted_[s]);
            }
    }

    double cellSize_ = 1;
    Vector<dim> origin_ = Vector<dim>::Zero();
    Coords dims_{};
    std::array<int, dim> axes_{};           // axes from fastest to slowest in the cell numbering
    std::vector<std::size_t> cellOf_;     // cell each particle was binned in
    std::vector<std::size_t> cellStart_;  // CSR offsets into sorted_
    std::vector<std::size_t> sorted_;     // particle indices by cell
};

}  // namespace msph
