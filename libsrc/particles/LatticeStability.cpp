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

//- rho0 c0^2 / p0 for the corrected forms' sound term (the header): c0 = 10 sqrt(g d), p0 = rho0 g d / 2.
constexpr double soundRatio = 200;

//- K(k) of a corrected pressure form by its dynamical matrix (the header): dx = 1, V = m = rho = p0 = 1.
template <int dim>
class CorrectedDynamics {
public:
    using Matrix = Eigen::Matrix<double, dim, dim>;
    using Moments = Eigen::Matrix<double, dim + 1, dim + 1>;
    using Moment = Eigen::Matrix<double, dim + 1, 1>;

    CorrectedDynamics(const SmoothingKernel& kernel, double hdx, PressureForm form)
        : kernel_(kernel), h_(hdx), R_(kernel.support() * hdx), form_(form) {
        // the patch: every lattice point within two supports of particle 0 (index 0), whose C_b
        // or displacement can change the force on 0
        const int n = static_cast<int>(std::ceil(2 * R_)) + 1, side = 2 * n + 1;
        std::vector<std::size_t> slot(static_cast<std::size_t>(std::pow(side, dim)), 0);  // grid cell -> patch index + 1
        auto cell = [&](const Vector<dim>& x) {
            std::size_t s = 0;
            for (int d = dim - 1; d >= 0; --d) s = s * side + static_cast<std::size_t>(std::lround(x[d]) + n);
            return s;
        };
        std::array<int, 3> c{};
        const int nz = dim == 3 ? n : 0;
        x_.push_back(Vector<dim>::Zero());
        for (c[2] = -nz; c[2] <= nz; ++c[2])
            for (c[1] = -n; c[1] <= n; ++c[1])
                for (c[0] = -n; c[0] <= n; ++c[0]) {
                    Vector<dim> x;
                    for (int d = 0; d < dim; ++d) x[d] = c[d];
                    if (x.squaredNorm() > 0 && x.norm() < 2 * R_ + 1) x_.push_back(x);
                }
        for (std::size_t j = 0; j < x_.size(); ++j) slot[cell(x_[j])] = j + 1;
        for (std::size_t b = 0; b < x_.size(); ++b)
            if (x_[b].norm() < R_) near_.push_back(b);
        // each near particle's neighbours in the patch, its moment matrix on the lattice and C
        neighbours_.resize(near_.size());
        A0_.resize(near_.size());
        C0_.resize(near_.size());
        for (std::size_t i = 0; i < near_.size(); ++i) {
            for (std::size_t c2 = 0; c2 < x_.size(); ++c2)
                if ((x_[c2] - x_[near_[i]]).norm() < R_ + 1e-3) neighbours_[i].push_back(c2);
            A0_[i] = moments(x_, i);
            C0_[i] = A0_[i].inverse();
        }
        // D_0j for every j within two supports, by central differences for one j of each set that the
        // lattice's symmetries (axes permuted, signs flipped) map onto each other: D_0(Sj) = S D_0j S^T
        std::vector<std::size_t> canonical(x_.size(), x_.size());
        std::vector<Matrix> S(x_.size());
        std::vector<Matrix> Dc(x_.size());
        for (std::size_t j = 0; j < x_.size(); ++j) {
            if (x_[j].norm() >= 2 * R_) continue;
            std::array<int, dim> axis;
            for (int d = 0; d < dim; ++d) axis[d] = d;
            std::stable_sort(axis.begin(), axis.end(),
                             [&](int p, int q) { return std::abs(x_[j][p]) > std::abs(x_[j][q]); });
            Vector<dim> c;
            S[j].setZero();
            for (int d = 0; d < dim; ++d) {
                c[d] = std::abs(x_[j][axis[d]]);
                S[j](axis[d], d) = x_[j][axis[d]] < 0 ? -1 : 1;  // x_j = S c
            }
            canonical[j] = slot[cell(c)] - 1;  // c is in the patch: |c| = |x_j|
        }
        const double eps = 1e-5;
        std::vector<Vector<dim>> x = x_;
        std::vector<Moments> C(near_.size());
        for (std::size_t j = 0; j < x_.size(); ++j) {
            if (canonical[j] != j) continue;  // beyond two supports, or another point's image
            Matrix D;
            for (int a = 0; a < dim; ++a) {
                Vector<dim> F[2];
                for (int side = 0; side < 2; ++side) {
                    x[j] = x_[j];
                    x[j][a] += side == 0 ? eps : -eps;
                    for (std::size_t i = 0; i < near_.size(); ++i) {
                        const std::size_t b = near_[i];
                        if (b == j) {
                            C[i] = moments(x, i).inverse();
                        } else if ((x_[j] - x_[b]).norm() < R_ + 1e-3) {  // only the term of j changes
                            C[i] = (A0_[i] - term(x_[j] - x_[b]) + term(x[j] - x[b])).inverse();
                        } else {
                            C[i] = C0_[i];
                        }
                    }
                    F[side] = force(x, C);
                }
                x[j] = x_[j];
                D.col(a) = (F[0] - F[1]) / (2 * eps);
            }
            Dc[j] = D;
        }
        // j and -j (an image of j: D_0(-j) = D_0j) enter K with the same cos(k . x_j): one of each pair,
        // counted twice
        for (std::size_t j = 0; j < x_.size(); ++j) {
            if (canonical[j] == x_.size()) continue;
            int d = 0;
            while (d < dim - 1 && x_[j][d] == 0) ++d;
            if (x_[j][d] < 0) continue;
            xj_.push_back(x_[j]);
            D_.push_back((j == 0 ? 1.0 : 2.0) * S[j] * Dc[canonical[j]] * S[j].transpose());
        }
    }

    //- K(k), and the directions along which sound changes the density (g_c) and pushes (g_m).
    void at(const Vector<dim>& k, Matrix& K, Vector<dim>& gContinuity, Vector<dim>& gForce) const {
        K.setZero();
        for (std::size_t j = 0; j < D_.size(); ++j) K -= 0.5 * std::cos(k.dot(xj_[j])) * D_[j];
        Vector<dim> g = Vector<dim>::Zero(), gc = Vector<dim>::Zero();
        for (std::size_t i = 1; i < near_.size(); ++i) {
            const Vector<dim> x_ab = x_[0] - x_[near_[i]];
            const double s = std::sin(k.dot(x_[near_[i]]));
            g += s * plain(x_ab);
            gc += s * corrected(C0_[0], x_ab);
        }
        gContinuity = form_ == PressureForm::plain ? g : gc;
        gForce = form_ == PressureForm::plain ? g : form_ == PressureForm::correctedConservative ? gc : Vector<dim>(0.5 * (g + gc));
    }

private:
    Moments term(const Vector<dim>& x_cb) const {  // V W p p^T of neighbour c of b, x_cb = x_c - x_b
        const double r = x_cb.norm();
        if (r >= R_) return Moments::Zero();
        Moment p;
        p << 1, x_cb / h_;
        return kernel_.W(r, h_) * p * p.transpose();
    }
    Moments moments(const std::vector<Vector<dim>>& x, std::size_t i) const {
        Moments A = Moments::Zero();
        for (const std::size_t c : neighbours_[i]) A += term(x[c] - x[near_[i]]);
        return A;
    }
    Vector<dim> plain(const Vector<dim>& x_ab) const {  // grad_a W_ab
        const double r = x_ab.norm();
        return x_ab * (kernel_.dWdr(r, h_) / r);
    }
    Vector<dim> corrected(const Moments& C_a, const Vector<dim>& x_ab) const {  // G_ab = W (C_a [1, -x_ab/h])_1..d / h
        Moment p;
        p << 1, -x_ab / h_;
        return kernel_.W(x_ab.norm(), h_) * (C_a * p).template tail<dim>() / h_;
    }
    //- The uniform pressure's force on particle 0 (per unit mass, p0 = 1), the self term cancelled.
    Vector<dim> force(const std::vector<Vector<dim>>& x, const std::vector<Moments>& C) const {
        Vector<dim> F = Vector<dim>::Zero();
        for (std::size_t i = 1; i < near_.size(); ++i) {
            const Vector<dim> x_ab = x[0] - x[near_[i]];
            if (x_ab.norm() >= R_) continue;
            const Vector<dim> G = corrected(C[0], x_ab) - corrected(C[i], -x_ab);  // G_ab - G_ba
            switch (form_) {
            case PressureForm::plain: F -= 2 * plain(x_ab); break;
            case PressureForm::correctedConservative: F -= G; break;
            case PressureForm::correctedStabilised: F -= 0.5 * G + plain(x_ab); break;
            case PressureForm::correctedConsistent: break;  // no force (the header)
            }
        }
        return F;
    }

    const SmoothingKernel& kernel_;
    double h_, R_;
    PressureForm form_;
    std::vector<Vector<dim>> x_;                       // the patch (x_[0] = particle 0)
    std::vector<std::size_t> near_;                    // the patch's points within R of 0, 0 first
    std::vector<std::vector<std::size_t>> neighbours_; // each near point's neighbours in the patch
    std::vector<Moments> A0_, C0_;                     // their moment matrices and inverses on the lattice
    std::vector<Vector<dim>> xj_;                      // the points j of D_0j, one of j and -j
    std::vector<Matrix> D_;                            // D_0j (+ D_0(-j))
};

//- The lowest real part of the eigenvalues of (rho0 c0^2 / 2 p0) g_m g_c^T + K, and the fastest growth.
template <int dim>
void eigenvalues(const Eigen::Matrix<double, dim, dim>& K, const Vector<dim>& gc, const Vector<dim>& gm, double& lambdaMin,
                 double& growth, double& largest) {
    using Mat = Eigen::Matrix<double, dim, dim>;
    const Mat M = (0.5 * soundRatio) * gm * gc.transpose() + K;
    const Eigen::EigenSolver<Mat> solver(M, false);  // named: a temporary's eigenvalues() would dangle in the loop
    for (const auto& l : solver.eigenvalues()) {
        lambdaMin = std::min(lambdaMin, l.real());
        growth = std::max(growth, std::sqrt(-2.0 * l).real());
        largest = std::max(largest, std::abs(l));
    }
}

template <int dim>
LatticeStability analyseCorrected(const SmoothingKernel& kernel, double hdx, PressureForm form, int samples) {
    if (form == PressureForm::correctedConsistent) return LatticeStability{0, 0, true};
    const CorrectedDynamics<dim> dynamics(kernel, hdx, form);
    double lambdaMin = 1e300, growth = 0, largest = 0;
    std::array<int, 3> i{};
    const int iz = dim == 3 ? samples : 0;
    // the wedge k_x >= k_y (>= k_z) of the zone: the lattice's symmetries map it onto the rest
    for (i[2] = 0; i[2] <= iz; ++i[2])
        for (i[1] = i[2]; i[1] <= samples; ++i[1])
            for (i[0] = i[1]; i[0] <= samples; ++i[0]) {
                Vector<dim> k;
                for (int d = 0; d < dim; ++d) k[d] = std::numbers::pi * i[d] / samples;
                if (k.squaredNorm() == 0) continue;
                Eigen::Matrix<double, dim, dim> K;
                Vector<dim> gc, gm;
                dynamics.at(k, K, gc, gm);
                eigenvalues<dim>(K, gc, gm, lambdaMin, growth, largest);
            }
    return LatticeStability{lambdaMin, growth, largest < 1e-9};
}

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
    return LatticeStability{lambdaMin, lambdaMin < 0 ? std::sqrt(-2 * lambdaMin) : 0, false};
}

const char* formName(PressureForm form) {
    switch (form) {
    case PressureForm::correctedConsistent: return "the corrected consistent";
    case PressureForm::correctedConservative: return "the corrected conservative";
    case PressureForm::correctedStabilised: return "the corrected stabilised";
    default: return "standard SPH's";
    }
}

}  // namespace

PressureForm pressureForm(bool corrected, const std::string& momentumGradient) {
    if (!corrected) return PressureForm::plain;
    if (momentumGradient == "conservative") return PressureForm::correctedConservative;
    if (momentumGradient == "stabilised") return PressureForm::correctedStabilised;
    return PressureForm::correctedConsistent;
}

template <int dim>
Eigen::MatrixXd latticeStiffness(const SmoothingKernel& kernel, double hdx, PressureForm form, const Vector<dim>& k) {
    const CorrectedDynamics<dim> dynamics(kernel, hdx, form);
    Eigen::Matrix<double, dim, dim> K;
    Vector<dim> gc, gm;
    dynamics.at(k, K, gc, gm);
    return K;
}

template Eigen::MatrixXd latticeStiffness<2>(const SmoothingKernel&, double, PressureForm, const Vector<2>&);
template Eigen::MatrixXd latticeStiffness<3>(const SmoothingKernel&, double, PressureForm, const Vector<3>&);

LatticeStability latticeStability(const SmoothingKernel& kernel, int dim, double hdx, PressureForm form, int samples) {
    if (form != PressureForm::plain)
        return dim == 2 ? analyseCorrected<2>(kernel, hdx, form, samples) : analyseCorrected<3>(kernel, hdx, form, samples);
    return dim == 2 ? analyse<2>(kernel, hdx, samples) : analyse<3>(kernel, hdx, samples);
}

std::string latticeWarning(const std::string& kernel, int dim, double hdx, const std::string& viscosityModel,
                           PressureForm form, double pairDamping) {
    if (viscosityModel == "artificial") return "";
    // measured: tutorials/stillWater2D, doc/stability.md
    const std::string damping = pairDamping > 0 ? "\n  pairDamping (on in this case) damps the rearrangement in part: in 2D "
                                                  "still water a square lattice stayed below 0.5% of sqrt(g d), in 3D a "
                                                  "cubic one reached 2.5%."
                                                : "";
    const auto* f = SmoothingKernel::table().find(kernel);
    if (!f) return "";
    const LatticeStability s = latticeStability(*(*f)(dim), dim, hdx, form);
    if (s.stable()) return "";
    char head[640];
    if (s.neutral) {
        std::snprintf(head, sizeof head,
                      "Warning: momentumGradient consistent with the kernel correction (system/msphSchemes): a "
                      "particle's own pressure exerts no force in this form, so nothing holds the particles' "
                      "lattice at rest under pressure p, and the %s model does not damp it: water at rest "
                      "disorders and moves (README, Stability).",
                      viscosityModel.c_str());
        return head + damping;
    }
    std::snprintf(head, sizeof head,
                  "Warning: kernel %s with hdx %g (system/msphSchemes): with %s pressure force a %s lattice of "
                  "particles at rest under pressure p is unstable (lattice analysis: growth rate %.2g "
                  "sqrt(p/rho0)/dx), and the %s model does not damp it: water at rest rearranges and moves "
                  "(README, Stability).",
                  kernel.c_str(), hdx, formName(form), dim == 3 ? "cubic" : "square", s.growthRate(),
                  viscosityModel.c_str());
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
            // the plain form screened on a coarse grid first (cheap); a corrected form's cost is its
            // dynamical matrix, the same for any grid
            if ((form != PressureForm::plain || latticeStability(*k, dim, t, form, 12).stable()) &&
                latticeStability(*k, dim, t, form).stable()) {
                char c[128];
                std::snprintf(c, sizeof c, "%s %s with hdx %.2f", choices.empty() ? "" : ",", name.c_str(), t);
                choices += c;
                break;
            }
    }
    if (!choices.empty())
        text += "\n  The lattice is stable in " + std::to_string(dim) + "D with" + choices +
                " (the bulk only: walls and surface can still move the water).";
    return text + damping;
}

}  // namespace msph
