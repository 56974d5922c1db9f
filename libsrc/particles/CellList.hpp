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
//
// Half cells (3D, buildHalfCells): each cell split in 2^dim, for the list's
// build (forEachAccepted), which visits only the runs of half cells that reach
// within the radius of a particle and still gives its neighbours in the order
// of the whole-cell walk: 2.5 times the sphere's volume is tested instead of
// 6.4 times (27 cells), and a sorted 3D build takes 1.5x less time, its result
// bitwise the same.
#pragma once

#include "core/Error.hpp"
#include "particles/Vector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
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

    //- As forEachCandidate, skipping the cells that `marked` (a byte per cell) does not flag.
    template <class F>
    void forEachCandidateMarked(std::size_t a, const std::vector<std::uint8_t>& marked, F&& f) const {
        forEachRowAround(coordsOf(cellOf_[a]), [&](std::size_t first, std::size_t last) MSPH_INLINE {
            for (std::size_t cell = first; cell <= last; ++cell)
                if (marked[cell])
                    for (std::size_t s = cellStart_[cell]; s < cellStart_[cell + 1]; ++s) f(sorted_[s]);
        });
    }

    std::size_t cellCount() const { return cellStart_.size() - 1; }

    //- As above, around an arbitrary point.
    template <class F>
    void forEachCandidateNear(const Vector<dim>& p, F&& f) const {
        forEachAround(cellCoords(p), f);
    }

    //- Bin the particles once more into half cells (side cellSize / 2), for
    //  forEachAccepted, from x in the current particle order (after a build or
    //  particlesWereSorted). Left out, and forEachAccepted walks whole cells,
    //  where the half cells would outnumber the particles twice and more (a
    //  sparse box; their offsets are 4 bytes each).
    void buildHalfCells(const std::vector<Vector<dim>>& x) {
        const std::size_t n = sorted_.size(), perHalf = std::size_t{1} << dim;
        const double halves = static_cast<double>(cellStart_.size() - 1) * static_cast<double>(perHalf);
        halfStart_.clear();
        halfPos_.clear();
        // in 2D the 3 x 3 cells are only 2.9 times the circle, and the walk of half cells cost
        // more than the candidates it saves (a sorted build 20% slower, benchInteractionPass)
        if (dim == 2 || halves > 2.0 * static_cast<double>(n) + 4096) return;
        for (int d = 0; d < dim; ++d) halfDims_[d] = 2 * dims_[d];
        const double half = cellSize_ / 2;
        std::vector<std::uint32_t> halfOf(n);
        halfStart_.assign(static_cast<std::size_t>(halves) + 1, 0);
        for (std::size_t k = 0; k < n; ++k) {
            // the half cell of the particle at position k of the cell order, within its own cell
            // whatever the rounding, so that every half cell lies in one cell
            const Coords c = coordsOf(cellOf_[sorted_[k]]);
            Coords h;
            for (int d = 0; d < dim; ++d) {
                const double q = std::floor((x[sorted_[k]][d] - origin_[d]) / half);
                h[d] = 2 * c[d] + (q >= static_cast<double>(2 * c[d] + 1));
            }
            halfOf[k] = static_cast<std::uint32_t>(linearIndex(h, halfDims_));
            ++halfStart_[halfOf[k] + 1];
        }
        std::partial_sum(halfStart_.begin(), halfStart_.end(), halfStart_.begin());
        std::vector<std::uint32_t> fill(halfStart_.begin(), halfStart_.end() - 1);
        halfPos_.resize(n);
        for (std::size_t k = 0; k < n; ++k) halfPos_[fill[halfOf[k]]++] = static_cast<std::uint32_t>(k);
    }

    //- What forEachAccepted keeps from one call to the next (one per thread): the rows of the
    //  cell it last walked around, and the marks.
    struct Walk {
        static constexpr int maxRows = dim == 3 ? 9 : 3;
        std::size_t cell = std::numeric_limits<std::size_t>::max();
        std::int64_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        int rows = 0;
        std::size_t first[maxRows], word[maxRows + 1];  // per row: its first position, its first word
        std::vector<std::uint64_t> bits;
    };

    //- Call emit(b) for every particle b that forEachCandidate(a, ...) visits and accept(b)
    //  accepts, in the same order, where accept(b) holds only for b closer than `radius`
    //  (at most the cell size) to p, a's position at the build. With half cells, only the
    //  runs of half cells that reach within `radius` of p are visited (in 3D about 2.5 times
    //  the sphere's volume, against 6.4 for the 27 cells); the accepted are marked in a bit
    //  per position of the cell order and emitted in that order, so the result is the
    //  whole-cell walk's, entry for entry.
    template <class Accept, class Emit>
    MSPH_INLINE void forEachAccepted(std::size_t a, const Vector<dim>& p, double radius, Accept&& accept, Emit&& emit,
                                     Walk& walk) const {
        if (halfPos_.empty() || !p.allFinite()) {
            forEachCandidate(a, [&](std::size_t b) MSPH_INLINE { if (accept(b)) emit(b); });
            return;
        }
        std::int64_t* const lo = walk.lo;
        std::int64_t* const hi = walk.hi;
        if (cellOf_[a] != walk.cell) {  // a sorted build's particles come cell by cell
            walk.cell = cellOf_[a];
            const Coords c = coordsOf(walk.cell);
            std::int64_t n[3];
            window(c, lo, hi, n);
            // the rows of whole cells (along axes_[0]) in the order forEachAround visits them
            walk.rows = 0;
            walk.word[0] = 0;
            forEachRowAround(c, [&](std::size_t first, std::size_t last) MSPH_INLINE {
                walk.first[walk.rows] = cellStart_[first];
                walk.word[walk.rows + 1] = walk.word[walk.rows] + (cellStart_[last + 1] - cellStart_[first] + 63) / 64;
                ++walk.rows;
            });
            if (walk.bits.size() < walk.word[walk.rows]) walk.bits.resize(walk.word[walk.rows]);
        }
        std::uint64_t* const bits = walk.bits.data();
        std::fill_n(bits, walk.word[walk.rows], std::uint64_t{0});
        // the half cells that may hold b within `radius`, in units of the half cell: the test in
        // the caller decides, so these bounds are widened by a margin far above any rounding
        const double perHalf = 2 / cellSize_, reach = (radius + 1e-9 * radius) * perHalf, margin = 1e-9 * reach;
        double q[3] = {0, 0, 0};
        for (int k = 0; k < dim; ++k) q[k] = (p[axes_[k]] - origin_[axes_[k]]) * perHalf;
        const auto halfRange = [&](int k, double from, double to, std::int64_t& h0, std::int64_t& h1) MSPH_INLINE {
            h0 = static_cast<std::int64_t>(std::max(std::floor(from), static_cast<double>(2 * lo[k])));
            h1 = static_cast<std::int64_t>(std::min(std::floor(to), static_cast<double>(2 * hi[k] + 1)));
        };
        const auto gap = [&](int k, std::int64_t h) MSPH_INLINE {  // from p to half cell h along axes_[k]
            const double below = static_cast<double>(h) - q[k], above = q[k] - static_cast<double>(h + 1);
            return std::max(std::max(below, above) - margin, 0.0);
        };
        const std::int64_t hn0 = halfDims_[axes_[0]], hn1 = halfDims_[axes_[1]];
        const std::int64_t rowsY = hi[1] - lo[1] + 1;
        std::int64_t z0 = 0, z1 = 0, y0, y1;
        if constexpr (dim == 3) halfRange(2, q[2] - reach, q[2] + reach, z0, z1);
        halfRange(1, q[1] - reach, q[1] + reach, y0, y1);
        double gy2[8];  // at most 6 half rows: the window of 3 cells
        for (std::int64_t hy = y0; hy <= y1; ++hy) gy2[hy - y0] = gap(1, hy) * gap(1, hy);
        for (std::int64_t hz = z0; hz <= z1; ++hz) {
            double gz = 0;
            if constexpr (dim == 3) gz = gap(2, hz);
            const double leftZ = reach * reach - gz * gz;
            for (std::int64_t hy = y0; hy <= y1; ++hy) {
                const double left = leftZ - gy2[hy - y0];
                if (left <= 0) continue;
                const double along = std::sqrt(left);
                std::int64_t x0, x1;
                halfRange(0, q[0] - along, q[0] + along, x0, x1);
                const int r = static_cast<int>(((hz >> 1) - lo[2]) * rowsY + ((hy >> 1) - lo[1]));
                const std::size_t bit0 = walk.word[r] * 64 - walk.first[r];  // bit of position k: k + bit0
                const std::size_t halfRow = static_cast<std::size_t>(hz * hn1 + hy) * static_cast<std::size_t>(hn0);
                // the positions increase within each half cell: the word being marked is held in a register
                std::size_t at = walk.word[r];
                std::uint64_t marks = 0;
                for (std::uint32_t m = halfStart_[halfRow + x0], end = halfStart_[halfRow + x1 + 1]; m < end; ++m) {
                    const std::size_t k = halfPos_[m], bit = k + bit0;
                    if ((bit >> 6) != at) [[unlikely]] {
                        bits[at] |= marks;
                        marks = 0;
                        at = bit >> 6;
                    }
                    marks |= static_cast<std::uint64_t>(accept(sorted_[k])) << (bit & 63);
                }
                bits[at] |= marks;
            }
        }
        for (int r = 0; r < walk.rows; ++r)
            for (std::size_t w = walk.word[r]; w < walk.word[r + 1]; ++w)
                for (std::uint64_t set = bits[w]; set; set &= set - 1)
                    emit(sorted_[walk.first[r] + (w - walk.word[r]) * 64 + static_cast<std::size_t>(__builtin_ctzll(set))]);
    }

    //- Bytes held by the half cells (buildHalfCells).
    double halfCellBytes() const {
        return static_cast<double>((halfStart_.capacity() + halfPos_.capacity()) * sizeof(std::uint32_t));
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
    //- The position in cell order of slab s's first particle (slabStart(slabs()) is the count);
    //  after a sorted build, its index.
    std::size_t slabStart(std::size_t s) const { return cellStart_[s * cellsPerSlab()]; }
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
    std::size_t linearIndex(const Coords& c) const { return linearIndex(c, dims_); }
    std::size_t linearIndex(const Coords& c, const Coords& dims) const {
        std::size_t i = 0;
        for (int k = dim - 1; k >= 0; --k) i = i * dims[axes_[k]] + c[axes_[k]];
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
        forEachRowAround(c, [&](std::size_t first, std::size_t last) MSPH_INLINE {
            for (std::size_t s = cellStart_[first]; s < cellStart_[last + 1]; ++s) f(sorted_[s]);
        });
    }

    //- The cells around c along axes_[0] (fastest), axes_[1], axes_[2]: [lo, hi] of n (1 beyond dim).
    MSPH_INLINE void window(const Coords& c, std::int64_t* lo, std::int64_t* hi, std::int64_t* n) const {
        for (int k = 0; k < 3; ++k) {
            lo[k] = hi[k] = 0;
            n[k] = 1;
        }
        for (int k = 0; k < dim; ++k) {
            const int d = axes_[k];
            lo[k] = std::max<std::int64_t>(c[d] - 1, 0);
            hi[k] = std::min<std::int64_t>(c[d] + 1, dims_[d] - 1);
            n[k] = dims_[d];
        }
    }

    //- Call row(first, last) for each row [first, last] of the 3^dim cells around c (cells along
    //  the fastest axis are consecutive: one contiguous range per row), in cell order.
    template <class Row>
    MSPH_INLINE void forEachRowAround(const Coords& c, Row&& row) const {
        std::int64_t lo[3], hi[3], n[3];
        window(c, lo, hi, n);
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
            for (std::int64_t j = lo[1]; j <= hi[1]; ++j) {
                const std::size_t r = static_cast<std::size_t>(k * n[1] + j);
                row(r * n[0] + lo[0], r * n[0] + hi[0]);
            }
    }

    double cellSize_ = 1;
    Vector<dim> origin_ = Vector<dim>::Zero();
    Coords dims_{};
    std::array<int, dim> axes_{};           // axes from fastest to slowest in the cell numbering
    std::vector<std::size_t> cellOf_;     // cell each particle was binned in
    std::vector<std::size_t> cellStart_;  // CSR offsets into sorted_
    std::vector<std::size_t> sorted_;     // particle indices by cell
    Coords halfDims_{};                   // half cells per axis (buildHalfCells)
    std::vector<std::uint32_t> halfStart_;  // CSR offsets into halfPos_, per half cell (empty: none)
    std::vector<std::uint32_t> halfPos_;    // positions of the cell order by half cell, increasing in each
};

}  // namespace msph
