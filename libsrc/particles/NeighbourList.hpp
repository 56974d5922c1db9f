// mSPH: one Verlet neighbour list, shared by every pass until its skin is used up.
//
// At a build, each particle a lists every b with |x_ab| < R, R = (the largest
// kernel support at the build) + skin, found through a cell list of side R
// (in 3D, for a fluid a, through its half cells: CellList::forEachAccepted).
// Boundary-boundary pairs are left out: no model needs them (fixed walls
// exchange nothing with each other). Between builds the list still holds
// every pair within the current support r_s as long as
//     r_s + 2 max_a |x_a - x_a(build)| <= R,
// whatever moved the particles: a stage, a whole step, a density filter or
// several steps. valid() tests that, with the positions at the build held in
// single precision and their largest rounding added to the displacement (so
// it never accepts what the exact test would refuse); the rule assumes no
// time scheme, and the solver asks before every use.
//
// A sorted build also reorders the particles by (cell, id), a key that
// depends on the positions alone, so a run continued from a written time
// reproduces the order of an uninterrupted run that rebuilt at that time.
// Each particle's list is in cell order: sums over it are taken in the same
// order for any thread count.
//
// Each pair once: a's list is in (cell, index) order, so the b after a in
// that order (forEachUpper) list every pair exactly once, owned by the
// earlier of the two. b then lies in a's slab of cells or the next one
// (CellList), so forEachOwner sweeps the slabs in parallel, an odd one only
// once its two even neighbours are done: two owners running at once never
// share a particle, and each particle receives its contributions in an order
// fixed by the positions alone, the same for any thread count.
//
// Storage: each entry is the 2-byte step from the entry before it (the first
// from a), since a sorted build lists a's neighbours in increasing index, in
// runs of adjacent cells; a step that does not fit is escaped and the index
// written in full. The part above a decodes from a as well (a fluid a lists
// itself last below it). In 3D this is 150 bytes per particle less than
// 4-byte indices (pass benchmark).
#pragma once

#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <ranges>
#include <vector>

namespace msph {

template <int dim>
class NeighbourList {
public:
    //- The distance added to the support; a build lists pairs within support + skin.
    explicit NeighbourList(double skin = 0) : skin_(skin) {}

    void setSkin(double skin) { skin_ = skin; }

    //- Whether every pair within `support` [m] of the current positions is
    //  listed (false before the first build).
    bool valid(const ParticleSet<dim>& P, double support) const {
        if (xBuild_.size() != P.size()) return false;
        const std::size_t n = P.size();
        double maxDisp2 = 0;
#pragma omp parallel for schedule(static) reduction(max : maxDisp2)
        for (std::size_t a = 0; a < n; ++a)
            maxDisp2 = std::max(maxDisp2, (P.x[a] - cells_.origin() - xBuild_[a].template cast<double>()).squaredNorm());
        const double room = radius_ - support;  // what the displacement of two particles may use
        const double disp = std::sqrt(maxDisp2) + buildRounding_;  // at least the true largest displacement
        return room >= 0 && 2 * disp <= room;
    }

    //- Build for `support` [m], reordering P by (cell, id); returns the order
    //  applied (new[i] = old[order[i]]) so the caller can permute what it
    //  holds per particle.
    const std::vector<std::size_t>& buildSorted(ParticleSet<dim>& P, double support) {
        radius_ = support + skin_;
        cells_.build(P.x, radius_, &P.id);
        order_ = cells_.cellOrder();
        P.permute(order_);
        cells_.particlesWereSorted();
        cells_.buildHalfCells(P.x);
        list(P);
        return order_;
    }

    //- Build for `support` [m] in the current particle order.
    void build(const ParticleSet<dim>& P, double support) {
        radius_ = support + skin_;
        cells_.build(P.x, radius_);
        cells_.buildHalfCells(P.x);
        list(P);
    }

    //- At least the number of particles forEach(a, f) calls f for (the words of a's list).
    std::size_t maxListed(std::size_t a) const { return end_[a] - start_[a]; }

    //- Call f(b) for every b listed for a (a itself included where a is fluid).
    //  The caller tests the distance against the current support.
    template <class F>
    void forEach(std::size_t a, F&& f) const {
        decode(entries(a), start_[a], end_[a], a, f);
    }

    //- Call f(b) for every particle binned within one cell of point p: every
    //  particle within the current support of p while the list is valid.
    template <class F>
    void forEachNear(const Vector<dim>& p, F&& f) const {
        cells_.forEachCandidateNear(p, f);
    }

    //- Call f(b) for every b listed for a that comes after a in (cell,
    //  index) order: over all a, every listed pair exactly once. Flattened:
    //  everything f calls is inlined into the loop (GCC otherwise inlines
    //  Eigen's small operations only while its budget for the translation
    //  unit lasts, and a call per pair is slow: build.pairLoopsInlined).
    template <class F>
    __attribute__((flatten)) void forEachUpper(std::size_t a, F&& f) const {
        decode(entries(a), upper_[a], end_[a], a, f);
    }

    //- Call owner(a) for every particle, in parallel, such that no two calls
    //  running at once touch a common particle through forEachUpper: each slab
    //  runs on one thread, in cell order; an even slab at any time, an odd slab
    //  s once the even slabs s - 1 and s + 1 (which it writes into and which
    //  write into it) are done. Each particle of slab s then receives the
    //  contributions of slab s - 1's owners and of its own in the same order as
    //  if all even slabs ran before all odd ones, whatever the thread count and
    //  schedule, with no barrier between the two.
    //  Each thread has a share of consecutive slabs, the same at every call
    //  until the next build (an equal part of the upper lists' words), so that
    //  a particle's data stay in one core's cache from pass to pass: taken
    //  from a shared counter, the slabs went to either thread at random and
    //  the two-thread 2D step at 1e4 particles ran 1.47x one thread instead of
    //  1.7x (doc/speed.md). A thread runs its even slabs, then claims those
    //  left of the others' shares, from their ends back (a thread slowed by
    //  other work is relieved), then the same for the odd slabs; a slab runs
    //  once, on the thread that claims it first. So every even slab has been
    //  claimed by a running thread, which does not wait, before any thread
    //  waits for one.
    template <class F>
    void forEachOwner(F&& owner) const {
        const std::size_t slabs = cells_.slabs();
        // zero (C++20 value-initialises atomics)
        std::vector<std::atomic<int>> done(slabs), claimed(slabs);
        const auto await = [](const std::atomic<int>& flag) {
            while (!flag.load(std::memory_order_acquire)) flag.wait(0, std::memory_order_acquire);
        };
#pragma omp parallel
        {
            const std::size_t T = static_cast<std::size_t>(omp_get_num_threads()), t = static_cast<std::size_t>(omp_get_thread_num());
            const std::vector<std::size_t> shares = ownerShares(T);  // thread u has [shares[u], shares[u + 1])
            const auto run = [&](std::size_t s) __attribute__((noinline)) {  // one copy of the owner loop
                if (claimed[s].exchange(1, std::memory_order_relaxed)) return;  // another thread's
                if (s % 2 == 1) {
                    await(done[s - 1]);
                    if (s + 1 < slabs) await(done[s + 1]);
                }
                cells_.forEachInSlab(s, owner);
                done[s].store(1, std::memory_order_release);
                done[s].notify_all();
            };
            for (std::size_t parity = 0; parity < 2; ++parity) {
                // its own slabs of this parity in order, then what is left of the others', each from its end
                for (std::size_t s = shares[t] + (shares[t] % 2 != parity); s < shares[t + 1]; s += 2) run(s);
                for (std::size_t k = 1; k < T; ++k) {
                    const std::size_t u = (t + k) % T;
                    for (std::size_t s = shares[u + 1]; s-- > shares[u];)
                        if (s % 2 == parity) run(s);
                }
            }
        }
    }

    //- The first slab of each of T threads' shares in forEachOwner, then slabs(): equal parts of
    //  the upper lists' words (counted per block of the list at the build, spread evenly within a
    //  block), each rounded to the first slab that starts at or after it.
    std::vector<std::size_t> ownerShares(std::size_t T) const {
        const std::size_t slabs = cells_.slabs(), n = cells_.slabStart(slabs);
        std::vector<std::size_t> first(T + 1, slabs);
        first[0] = 0;
        if (upperBefore_.empty() || upperBefore_.back() == 0) return first;  // thread 0 has them all
        const auto slabIndices = std::views::iota(std::size_t{0}, slabs);
        for (std::size_t k = 1; k < T; ++k) {
            const double target = static_cast<double>(upperBefore_.back()) * k / T;  // below the total
            const std::size_t block = std::ranges::upper_bound(upperBefore_, target) - upperBefore_.begin() - 1;
            const double words = static_cast<double>(upperBefore_[block + 1] - upperBefore_[block]);
            const double part = (target - static_cast<double>(upperBefore_[block])) / words;
            const std::size_t begin = std::min(n, block * blockSize + static_cast<std::size_t>(part * blockSize));
            const auto slab = std::ranges::lower_bound(slabIndices, begin, {}, [&](std::size_t s) { return cells_.slabStart(s); });
            first[k] = slab == slabIndices.end() ? slabs : *slab;
        }
        return first;
    }

    //- The particles [begin, end) of thread t of T for a loop whose work is in its fluid
    //  particles: whole blocks of the list, split so that each thread has about the same
    //  number of fluid particles. (The cell order puts the fluid together: a static split by
    //  index gives one of two threads about 70% of the fluid of the 3D step benchmark's dam
    //  break, counted from its geometry.) The split depends on the build alone, and each
    //  particle's work on nothing else: results do not change.
    std::pair<std::size_t, std::size_t> fluidShare(std::size_t t, std::size_t T, std::size_t n) const {
        const auto split = [&](std::size_t k) -> std::size_t {  // the start of share k
            if (k == 0) return 0;
            if (k >= T || fluidBefore_.empty()) return n;
            const std::size_t target = (fluidBefore_.back() * k + T / 2) / T;
            const auto block = std::lower_bound(fluidBefore_.begin(), fluidBefore_.end(), target) - fluidBefore_.begin();
            return std::min(n, static_cast<std::size_t>(block) * blockSize);
        };
        return {split(t), split(t + 1)};
    }
    //- fluidShare of the calling thread in the current parallel region.
    std::pair<std::size_t, std::size_t> threadFluidShare(std::size_t n) const {
        return fluidShare(static_cast<std::size_t>(omp_get_thread_num()), static_cast<std::size_t>(omp_get_num_threads()), n);
    }

    long builds() const { return builds_; }
    const CellList<dim>& cells() const { return cells_; }
    //- Bytes held per particle (list, offsets, cells and half cells, positions at the build).
    double bytesPerParticle() const {
        const double n = std::max<double>(1, static_cast<double>(start_.size()));
        double listed = 0;
        for (const auto& block : blocks_) listed += static_cast<double>(block.capacity() * sizeof(Word));
        return (listed + (start_.capacity() + end_.capacity() + upper_.capacity()) * sizeof(std::uint32_t) +
                xBuild_.capacity() * sizeof(BuildPosition) + cells_.halfCellBytes() + fluidCells_.capacity()) / n +
               2 * sizeof(std::size_t);
    }

private:
    //- One pass over the cells, block by block of particles (in parallel, any order): each
    //  block's lists go into that block's own buffer, kept from build to build, so nothing is
    //  counted twice, copied or allocated again. Every list is the same for any thread count.
    void list(const ParticleSet<dim>& P) {
        const std::size_t n = P.size();
        if (n > std::numeric_limits<std::uint32_t>::max()) fatalCode("neighbour list: more than 2^32 particles");
        const double R2 = radius_ * radius_;
        const std::size_t blocks = (n + blockSize - 1) / blockSize;
        blocks_.resize(blocks);
        fluidBefore_.assign(blocks + 1, 0);
        upperBefore_.assign(blocks + 1, 0);
        start_.resize(n);
        end_.resize(n);
        upper_.resize(n);
        if constexpr (dim == 3) {  // the cells that hold fluid, for the walls' lists
            fluidCells_.assign(cells_.cellCount(), 0);
            for (std::size_t a = 0; a < n; ++a)
                if (P.type[a] == fluid) fluidCells_[cells_.cellOf(a)] = 1;
        }
#pragma omp parallel
        {
            std::vector<std::uint32_t> listed;  // one particle's neighbours, then encoded
            listed.reserve(256);
            std::vector<Word> own;
            typename CellList<dim>::Walk walk;  // the cell list's scratch
#pragma omp for schedule(dynamic, 1)
            for (std::size_t block = 0; block < blocks; ++block) {
                // the block's buffer is held in this thread's own vector while it is filled: the vectors
                // of neighbouring blocks share cache lines, and two threads growing them per particle
                // (and counting fluid into one array) took the two-thread build 2x the CPU time of one
                own.swap(blocks_[block]);
                own.clear();
                std::size_t fluidHere = 0, upperHere = 0;
                for (std::size_t a = block * blockSize, last = std::min(n, a + blockSize); a < last; ++a) {
                    const std::size_t cell_a = cells_.cellOf(a);
                    const Vector<dim> x_a = P.x[a];
                    const bool fluidA = P.type[a] == fluid;
                    std::size_t lower = 0;  // how many come before a in (cell, index) order
                    listed.clear();
                    const auto emit = [&](std::size_t b) MSPH_INLINE {
                        listed.push_back(static_cast<std::uint32_t>(b));
                        const std::size_t cell_b = cells_.cellOf(b);  // candidates come in (cell, index) order
                        if (cell_b < cell_a || (cell_b == cell_a && b <= a)) lower = listed.size();
                    };
                    const auto near = [&](std::size_t b) MSPH_INLINE { return !((x_a - P.x[b]).squaredNorm() >= R2); };
                    if (fluidA) {
                        cells_.forEachAccepted(a, x_a, radius_, near, emit, walk);
                    } else {
                        // a wall particle lists only fluid: most of its candidates are walls, which a
                        // branch on the type skips at less cost than the half cells' distance tests;
                        // in 3D the cells without fluid are not visited (in 2D that made the build of
                        // a case with few walls 15% slower, benchInteractionPass)
                        const auto fluidNear = [&](std::size_t b) MSPH_INLINE {
                            if (P.type[b] == fluid && near(b)) emit(b);
                        };
                        if constexpr (dim == 3)
                            cells_.forEachCandidateMarked(a, fluidCells_, fluidNear);
                        else
                            cells_.forEachCandidate(a, fluidNear);
                    }
                    start_[a] = static_cast<std::uint32_t>(own.size());
                    upper_[a] = static_cast<std::uint32_t>(encodeList(own, listed, lower, a));
                    end_[a] = static_cast<std::uint32_t>(own.size());
                    fluidHere += fluidA;
                    upperHere += end_[a] - upper_[a];
                }
                fluidBefore_[block + 1] = fluidHere;
                upperBefore_[block + 1] = upperHere;
                // push_back's doubling can leave a block up to twice its size (+170 bytes per particle
                // in 3D): keep at most 1/8 spare, re-allocated with 1/16 spare for the next build's growth
                if (own.capacity() > own.size() + own.size() / 8) {
                    std::vector<Word> tight;
                    tight.reserve(own.size() + own.size() / 16);
                    tight.assign(own.begin(), own.end());
                    own.swap(tight);
                }
                own.swap(blocks_[block]);
            }
        }
        std::partial_sum(fluidBefore_.begin(), fluidBefore_.end(), fluidBefore_.begin());
        std::partial_sum(upperBefore_.begin(), upperBefore_.end(), upperBefore_.begin());
        // the positions at the build from the cells' origin, in single precision: valid() adds the
        // largest rounding to the displacement, so it never passes a list the exact test would not
        xBuild_.resize(n);
        double rounding2 = 0;
#pragma omp parallel for schedule(static) reduction(max : rounding2)
        for (std::size_t a = 0; a < n; ++a) {
            const Vector<dim> x = P.x[a] - cells_.origin();
            xBuild_[a] = x.template cast<float>();
            rounding2 = std::max(rounding2, (xBuild_[a].template cast<double>() - x).squaredNorm());
        }
        buildRounding_ = std::sqrt(rounding2);
        ++builds_;
    }

    //- Particles per block of the list: a block's lists are built by one thread into one buffer.
    static constexpr std::size_t blockSize = 1024;

    //- An entry (see the header): a 2-byte step, or the escape word and the index in two words.
    using Word = std::int16_t;
    static constexpr Word escape = std::numeric_limits<Word>::min();

    static void encode(std::vector<Word>& own, std::size_t prev, std::size_t b, bool full) {
        const auto step = static_cast<std::ptrdiff_t>(b) - static_cast<std::ptrdiff_t>(prev);
        if (!full && step > escape && step <= std::numeric_limits<Word>::max()) {
            own.push_back(static_cast<Word>(step));
        } else {
            own.push_back(escape);
            own.push_back(static_cast<Word>(static_cast<std::uint16_t>(b & 0xffffu)));
            own.push_back(static_cast<Word>(static_cast<std::uint16_t>(b >> 16)));
        }
    }

    //- Append a's entries (listed, the first `lower` of them before a); returns the word where
    //  the part above a starts. That part is decoded from a on its own: its first entry is a step
    //  from a as it is when a (fluid) lists itself last below, or written in full. Where every
    //  step fits (nearly always) the words are written in one loop without branches.
    static std::size_t encodeList(std::vector<Word>& own, const std::vector<std::uint32_t>& listed,
                                  std::size_t lower, std::size_t a) {
        const std::size_t count = listed.size(), w = own.size();
        if (count == 0) return w;
        own.resize(w + count);
        Word* out = own.data() + w;
        const auto first = static_cast<std::int64_t>(listed[0]) - static_cast<std::int64_t>(a);
        bool fits = first > escape && first <= std::numeric_limits<Word>::max() &&
                    (lower == 0 || lower == count || listed[lower - 1] == a);
        out[0] = static_cast<Word>(first);
        for (std::size_t k = 1; k < count; ++k) {
            const auto step = static_cast<std::int64_t>(listed[k]) - static_cast<std::int64_t>(listed[k - 1]);
            fits &= step > escape && step <= std::numeric_limits<Word>::max();
            out[k] = static_cast<Word>(step);
        }
        if (fits) return w + lower;
        own.resize(w);
        std::size_t prev = a, upper = w;
        for (std::size_t k = 0; k < count; ++k) {
            if (k == lower) upper = own.size();
            encode(own, prev, listed[k], k == lower && prev != a);
            prev = listed[k];
        }
        return lower == count ? own.size() : upper;
    }

    const Word* entries(std::size_t a) const { return blocks_[a / blockSize].data(); }

    //- Call f(b) for the words [k, end) of a's list, k its start or its upper part's.
    template <class F>
    MSPH_INLINE static void decode(const Word* w, std::uint32_t k, std::uint32_t end, std::size_t a, F& f) {
        std::size_t prev = a;
        while (k < end) {
            const Word step = w[k++];
            if (step == escape) [[unlikely]] {
                prev = static_cast<std::size_t>(static_cast<std::uint16_t>(w[k])) |
                       static_cast<std::size_t>(static_cast<std::uint16_t>(w[k + 1])) << 16;
                k += 2;
            } else {
                prev += static_cast<std::size_t>(static_cast<std::ptrdiff_t>(step));
            }
            f(prev);
        }
    }

    double skin_;
    double radius_ = 0;
    long builds_ = 0;
    CellList<dim> cells_;
    std::vector<std::size_t> order_;
    std::vector<std::vector<Word>> blocks_;  // neighbours of each block of particles, per particle in cell order
    std::vector<std::uint32_t> start_, end_; // per particle, its words in its block's buffer
    std::vector<std::uint32_t> upper_;       // per particle, the first word after it in (cell, index) order
    std::vector<std::size_t> fluidBefore_;   // fluid particles in the blocks before each block
    std::vector<std::size_t> upperBefore_;   // words above the owner (forEachUpper's) in the blocks before each block
    std::vector<std::uint8_t> fluidCells_;   // per cell of the build, whether it holds fluid
    using BuildPosition = Eigen::Matrix<float, dim, 1>;
    std::vector<BuildPosition> xBuild_;  // positions at the build from cells_.origin()
    double buildRounding_ = 0;           // the largest |x - xBuild_| at the build
};

}  // namespace msph
