#include "particles/ParticleGenerators.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace msph {

namespace {

int cellsAlong(double length, double dx) { return static_cast<int>(std::floor(length / dx + 1e-9)); }

// Positions min + (i + 1/2 + offset) dx inside [lo, hi).
std::vector<double> axisPoints(double min, double lo, double hi, double dx, double offset) {
    std::vector<double> t;
    const int first = static_cast<int>(std::ceil((lo - min) / dx - 0.5 - offset - 1e-9));
    for (int i = first;; ++i) {
        const double v = min + (i + 0.5 + offset) * dx;
        if (v >= hi - 1e-9 * dx) break;
        t.push_back(v);
    }
    return t;
}

}  // namespace

template <int dim>
std::vector<Vector<dim>> fillBox(const Vector<dim>& min, const Vector<dim>& max, double dx) {
    std::array<int, 3> n{1, 1, 1};
    for (int d = 0; d < dim; ++d) n[d] = cellsAlong(max[d] - min[d], dx);
    std::vector<Vector<dim>> x;
    x.reserve(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const int idx[3] = {i, j, k};
                Vector<dim> p;
                for (int d = 0; d < dim; ++d) p[d] = min[d] + (idx[d] + 0.5) * dx;
                x.push_back(p);
            }
    return x;
}

template <int dim>
std::vector<Vector<dim>> wallBox(const Vector<dim>& min, const Vector<dim>& max, double dx, int layers,
                                 WallLayout layout, const std::array<bool, 2 * dim>& open) {
    const bool staggered = layout == WallLayout::staggered;
    const double thickness = staggered ? (layers + 1) * 0.5 * dx : layers * dx;
    std::vector<Vector<dim>> x;
    for (int k = 0; k < dim; ++k)
        for (int side = 0; side < 2; ++side) {
            if (open[2 * k + side]) continue;
            for (int l = 0; l < layers; ++l) {
                const double depth = staggered ? (1 + l) * 0.5 * dx : (l + 0.5) * dx;
                const double normal = side ? max[k] + depth : min[k] - depth;
                const double offset = staggered && (l % 2) ? 0.5 : 0.0;
                // The face normal to axis k covers the corners along axes j < k
                // (extended through the walls there), and only its own extent
                // along j > k: every corner is filled exactly once.
                std::array<std::vector<double>, 3> t;
                for (int j = 0; j < dim; ++j) {
                    if (j == k) continue;
                    const bool extend = j < k;
                    const double lo = min[j] - (extend && !open[2 * j] ? thickness : 0.0);
                    const double hi = max[j] + (extend && !open[2 * j + 1] ? thickness : 0.0);
                    t[j] = axisPoints(min[j], lo, hi, dx, offset);
                }
                t[k] = {normal};
                for (int d = dim; d < 3; ++d) t[d] = {0.0};
                for (double c2 : t[2])
                    for (double c1 : t[1])
                        for (double c0 : t[0]) {
                            const double c[3] = {c0, c1, c2};
                            Vector<dim> p;
                            for (int d = 0; d < dim; ++d) p[d] = c[d];
                            x.push_back(p);
                        }
            }
        }
    // Remove duplicates (none expected; guards user boxes that touch).
    auto key = [dx](const Vector<dim>& p) {
        std::array<long long, 3> q{0, 0, 0};
        for (int d = 0; d < dim; ++d) q[d] = std::llround(p[d] / (0.01 * dx));
        return q;
    };
    std::sort(x.begin(), x.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
    x.erase(std::unique(x.begin(), x.end(), [&](const auto& a, const auto& b) { return key(a) == key(b); }), x.end());
    return x;
}

template <int dim>
std::vector<Vector<dim>> solidBox(const Vector<dim>& min, const Vector<dim>& max, double dx, int layers,
                                  const std::array<bool, 2 * dim>& open) {
    std::vector<Vector<dim>> x;
    const double thickness = (layers - 1e-9) * dx;
    // the lattice centred in the box: its outer rows equally far from both faces of an axis
    Vector<dim> lo = min, hi = max;
    for (int d = 0; d < dim; ++d) {
        const double spare = (max[d] - min[d]) - cellsAlong(max[d] - min[d], dx) * dx;
        lo[d] += 0.5 * spare;
        hi[d] -= 0.5 * spare;
    }
    for (const auto& p : fillBox<dim>(lo, hi, dx)) {
        bool inLayers = false;
        for (int k = 0; k < dim; ++k)
            inLayers = inLayers || (!open[2 * k] && p[k] - min[k] < thickness) ||
                       (!open[2 * k + 1] && max[k] - p[k] < thickness);
        if (inLayers) x.push_back(p);
    }
    return x;
}

int faceIndex(const std::string& name, int dim) {
    static const char* names[6] = {"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    for (int i = 0; i < 2 * dim; ++i)
        if (name == names[i]) return i;
    return -1;
}

template std::vector<Vector<2>> fillBox<2>(const Vector<2>&, const Vector<2>&, double);
template std::vector<Vector<3>> fillBox<3>(const Vector<3>&, const Vector<3>&, double);
template std::vector<Vector<2>> solidBox<2>(const Vector<2>&, const Vector<2>&, double, int, const std::array<bool, 4>&);
template std::vector<Vector<3>> solidBox<3>(const Vector<3>&, const Vector<3>&, double, int, const std::array<bool, 6>&);
template std::vector<Vector<2>> wallBox<2>(const Vector<2>&, const Vector<2>&, double, int, WallLayout,
                                           const std::array<bool, 4>&);
template std::vector<Vector<3>> wallBox<3>(const Vector<3>&, const Vector<3>&, double, int, WallLayout,
                                           const std::array<bool, 6>&);

}  // namespace msph
