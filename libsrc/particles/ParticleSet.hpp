// mSPH: particle storage as a structure of arrays.
//
// Fields have names (those of the files in a time directory): positions, U,
// rho, mass, type, id. A persistent id survives every re-sort, so output
// order and restarts are reproducible.
#pragma once

#include "particles/Vector.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace msph {

enum ParticleType : std::uint8_t { fluid = 0, boundary = 1 };

template <int dim>
struct ParticleSet {
    std::vector<Vector<dim>> x;     // positions [m]
    std::vector<Vector<dim>> u;     // velocity [m/s]
    std::vector<double> rho;        // density [kg/m^3]
    std::vector<double> m;          // mass [kg]
    std::vector<std::uint8_t> type; // ParticleType
    std::vector<std::int64_t> id;   // persistent id

    std::size_t size() const { return x.size(); }

    void add(const Vector<dim>& xa, const Vector<dim>& ua, double rhoa, double ma, ParticleType t) {
        x.push_back(xa);
        u.push_back(ua);
        rho.push_back(rhoa);
        m.push_back(ma);
        type.push_back(t);
        id.push_back(static_cast<std::int64_t>(id.size()));
    }

    std::size_t count(ParticleType t) const {
        return static_cast<std::size_t>(std::count(type.begin(), type.end(), static_cast<std::uint8_t>(t)));
    }

    //- Reorder every field: new[i] = old[order[i]].
    void permute(const std::vector<std::size_t>& order) {
        permuteField(x, order);
        permuteField(u, order);
        permuteField(rho, order);
        permuteField(m, order);
        permuteField(type, order);
        permuteField(id, order);
    }

    //- Indices sorted by persistent id (the output order).
    std::vector<std::size_t> idOrder() const {
        std::vector<std::size_t> order(size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
        return order;
    }

    template <class T>
    static void permuteField(std::vector<T>& f, const std::vector<std::size_t>& order) {
        std::vector<T> out(order.size());
        for (std::size_t i = 0; i < order.size(); ++i) out[i] = f[order[i]];
        f.swap(out);
    }
};

}  // namespace msph
