#include "particles/LatticeStability.hpp"

#include "particles/Vector.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace msph {

template <int dim>
LatticeSums<dim>::LatticeSums(const SmoothingKernel& kernel, double hdx) {
    const int n = static_cast<int>(std::ceil(kernel.support() * hdx));
    std::array<int, 3> c{};
    const int nz = dim == 3 ? n : 0;
    for (c[2] = -nz; c[2] <= nz; ++c[2])
        for (c[1] = -n; c[1] <= n; ++c[1])
            for (c[0] = -n; c[0] <= n; ++c[0]) {
                Vector<dim> x;
                for (int d = 0; d < dim; ++d) x[d] = c[d];
                const double r = x.norm();
                if (r == 0 || r >= kernel.support() * hdx) continue;
                const Vector<dim> e = x / r;
                const double dW = kernel.dWdr(r, hdx), d2W = kernel.d2Wdr2(r, hdx);
                R_.push_back(x);
                gradW_.push_back(dW * e);
                H_.push_back(d2W * e * e.transpose() + (dW / r) * (Matrix::Identity() - e * e.transpose()));
            }
}

template <int dim>
std::pair<typename LatticeSums<dim>::Matrix, Vector<dim>> LatticeSums<dim>::at(const Vector<dim>& k) const {
    Matrix K = Matrix::Zero();
    Vector<dim> g = Vector<dim>::Zero();
    for (std::size_t j = 0; j < R_.size(); ++j) {
        const double phase = k.dot(R_[j]);
        K += (1 - std::cos(phase)) * H_[j];
        g += std::sin(phase) * gradW_[j];
    }
    return {K, g};
}

template class LatticeSums<2>;
template class LatticeSums<3>;

namespace {

template <int dim>
LatticeStability analyse(const SmoothingKernel& kernel, double hdx, int samples) {
    using Mat = typename LatticeSums<dim>::Matrix;
    const LatticeSums<dim> sums(kernel, hdx);
    double lambdaMin = 1e300;
    std::array<int, 3> i{};
    const int iz = dim == 3 ? samples : 0;
    for (i[2] = 0; i[2] <= iz; ++i[2])
        for (i[1] = 0; i[1] <= samples; ++i[1])
            for (i[0] = 0; i[0] <= samples; ++i[0]) {
                Vector<dim> k;
                for (int d = 0; d < dim; ++d) k[d] = std::numbers::pi * i[d] / samples;
                if (k.squaredNorm() == 0) continue;
                const auto [K, g] = sums.at(k);
                double lambda;
                if (g.norm() <= 1e-12) {
                    lambda = Eigen::SelfAdjointEigenSolver<Mat>(K, Eigen::EigenvaluesOnly).eigenvalues()[0];
                } else {  // K on the plane (line in 2D) orthogonal to g
                    const Vector<dim> e = g.normalized();
                    const Mat P = Mat::Identity() - e * e.transpose();
                    // P K P has eigenvalue 0 along e; add a large multiple of e e^T so it is never the lowest
                    const double big = 1e3 * (1 + K.norm());
                    lambda = Eigen::SelfAdjointEigenSolver<Mat>(P * K * P + big * e * e.transpose(),
                                                                Eigen::EigenvaluesOnly).eigenvalues()[0];
                }
                lambdaMin = std::min(lambdaMin, lambda);
            }
    return LatticeStability{lambdaMin};
}

}  // namespace

double LatticeStability::growthRate() const { return lambdaMin < 0 ? std::sqrt(-2 * lambdaMin) : 0; }

LatticeStability latticeStability(const SmoothingKernel& kernel, int dim, double hdx, int samples) {
    return dim == 2 ? analyse<2>(kernel, hdx, samples) : analyse<3>(kernel, hdx, samples);
}

std::string latticeWarning(const std::string& kernel, int dim, double hdx, const std::string& viscosityModel) {
    if (viscosityModel == "artificial") return "";
    const auto* f = SmoothingKernel::table().find(kernel);
    if (!f) return "";
    const LatticeStability s = latticeStability(*(*f)(dim), dim, hdx);
    if (s.stable()) return "";
    char head[512];
    std::snprintf(head, sizeof head,
                  "Warning: kernel %s with hdx %g (system/msphSchemes): a %s lattice of particles at rest under "
                  "pressure p is unstable (lattice analysis: growth rate %.2g sqrt(p/rho0)/dx), and the %s model "
                  "does not damp it: water at rest rearranges and moves (README, Stability).",
                  kernel.c_str(), hdx, dim == 3 ? "cubic" : "square", s.growthRate(), viscosityModel.c_str());
    std::string text = head;
    // the stable hdx nearest to the case's (the lower of two as near), for each registered kernel, in steps
    // of 0.05 over [1, 2]: the candidates in order of distance, the first stable one taken
    std::vector<double> candidates;
    for (int j = 20; j <= 40; ++j) candidates.push_back(0.05 * j);
    std::stable_sort(candidates.begin(), candidates.end(),
                     [hdx](double x, double y) { return std::abs(x - hdx) < std::abs(y - hdx); });
    std::string choices;
    for (const std::string& name : SmoothingKernel::table().names()) {
        const auto k = (*SmoothingKernel::table().find(name))(dim);
        for (const double t : candidates)
            if (latticeStability(*k, dim, t, 12).stable() && latticeStability(*k, dim, t).stable()) {
                char c[128];
                std::snprintf(c, sizeof c, "%s %s with hdx %.2f", choices.empty() ? "" : ",", name.c_str(), t);
                choices += c;
                break;
            }
    }
    if (!choices.empty()) text += "\n  Stable in " + std::to_string(dim) + "D:" + choices + ".";
    return text;
}

}  // namespace msph
