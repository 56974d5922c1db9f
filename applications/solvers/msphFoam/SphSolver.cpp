#include "SphSolver.hpp"

#include "corrections/MomentMatrix.hpp"
#include "particles/CaseSettings.hpp"
#include "particles/LatticeStability.hpp"

#include <omp.h>

#include <csignal>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <tuple>

namespace msph {

namespace fs = std::filesystem;

namespace {

// Measured (doc/stability.md, "The fall-back threshold"): below this reciprocal condition number the
// corrected gradient's row sum h sum_b V_b |G_ab| reaches several times the lattice's (6-7.5x at
// 0.001-0.01, at most 1.6x above 0.01 in the Kleefsman front), a mode faster than a CFL 0.3 step follows.
constexpr double lopsidedCondition = 0.05;

// Signals, seen by the loop after each step (a handler only sets a flag).
volatile std::sig_atomic_t stopSignal = 0;   // SIGINT or SIGTERM received
volatile std::sig_atomic_t writeNowSignal = 0;  // SIGUSR1 received

extern "C" void onStopSignal(int sig) {
    if (stopSignal) {  // a second one: abort at once
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }
    stopSignal = sig;
}
extern "C" void onWriteSignal(int) { writeNowSignal = 1; }

//- Installs the handlers for the lifetime of a run, then restores the previous ones.
struct SignalHandlers {
    using Handler = void (*)(int);
    Handler oldInt, oldTerm, oldUsr1;
    SignalHandlers() {
        stopSignal = 0;
        writeNowSignal = 0;
        oldInt = std::signal(SIGINT, onStopSignal);
        oldTerm = std::signal(SIGTERM, onStopSignal);
        oldUsr1 = std::signal(SIGUSR1, onWriteSignal);
    }
    ~SignalHandlers() {
        std::signal(SIGINT, oldInt);
        std::signal(SIGTERM, oldTerm);
        std::signal(SIGUSR1, oldUsr1);
    }
};

}  // namespace

template <int dim>
SphSolver<dim>::SphSolver(const std::string& caseDir, const Dictionary& controlDict)
    : caseDir_(caseDir), runTime_(controlDict, caseDir) {
    std::error_code noStamp;
    controlDictStamp_ = fs::last_write_time(caseDir + "/system/controlDict", noStamp);
    logInterval_ = controlDict.getOrDefault<long>("logInterval", 100);
    if (logInterval_ < 1) controlDict.fatal(controlDict.entry("logInterval"), "must be at least 1 (steps)");

    const Dictionary schemes = Dictionary::read(caseDir + "/system/msphSchemes");
    s_ = readSphSettings<dim>(caseDir, schemes);
    readSchemes(schemes);
    const Dictionary turbulence = Dictionary::read(caseDir + "/constant/turbulenceProperties");
    turbulence.checkKeys({"model", "artificialCoeffs", "laminarCoeffs", "laminarSPSCoeffs"});
    boundary_ = BoundaryModel<dim>::New(s_, schemes.subDict("boundary"));
    s_.boundaryContinuity = boundary_->integratesDensity();
    s_.wallBackstop = boundary_->backstop();
    pass_ = InteractionPass<dim>::New(s_, schemes, turbulence);
    warnings_ = latticeWarning(s_.kernel, dim, s_.h / s_.dx, turbulence.get<std::string>("model"),
                               pressureForm(pass_->usesMomentMatrices(),
                                            schemes.getOrDefault<std::string>("momentumGradient", "consistent")),
                               s_.pairDamping);
    if (pass_->usesMomentMatrices() && s_.minReciprocalCondition < lopsidedCondition) {
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      "Warning: completenessCoeffs { minReciprocalCondition %g; } (system/msphSchemes): the correction "
                      "then takes neighbourhoods of a few particles on one side (a thin front, spray), whose corrected "
                      "gradient is several times the lattice's and too stiff for a CFL 0.3 step (README, Stability); "
                      "the tutorials use 0.1.",
                      s_.minReciprocalCondition);
        warnings_ += (warnings_.empty() ? "" : "\n") + std::string(buf);
    }

    std::vector<double> pRead;
    P_ = readTimeDirectory<dim>(caseDir, runTime_.startName(), state_, &pRead);
    if (P_.count(fluid) == 0)
        fatalInput(caseDir + "/" + runTime_.startName() + "/particles/type", 0, "", "the case has no fluid particles");
    // state_.time is uniform/time's value, not the directory name (rounded to
    // timePrecision); the time scheme takes back what it carried, if anything
    scheme_->restore(readCarriedState<dim>(caseDir, runTime_.startName(), P_.size()));

    std::tie(domainMin_, domainMax_) = caseDomain(schemes, P_);
    escape_ = domainEscapes(schemes);
    readFunctionObjects();
}

template <int dim>
void SphSolver<dim>::readSchemes(const Dictionary& d) {
    d.checkKeys({"kernel", "smoothingLength", "kernelCorrection", "completenessCoeffs", "momentumGradient", "densityDiffusion", "acousticDamper", "pairDamping",
                 "densityFilter", "particleShifting", "xsph", "timeScheme", "CFL", "boundary", "domain",
                 "neighbourSkin"});
    neighbours_.setSkin(d.getPositiveOrDefault("neighbourSkin", 0.2) * s_.h);
    densityFilter_ = DensityFilter<dim>::New(s_, d);
    shifting_ = ParticleShifting<dim>::New(s_, d);
    scheme_ = TimeScheme<dim>::New(d);
    kernel_ = SmoothingKernel::New(d, dim);
}

template <int dim>
void SphSolver<dim>::readFunctionObjects() {
    const std::string file = caseDir_ + "/system/probesDict";
    if (!fs::exists(file)) return;
    const typename FunctionObject<dim>::Context common{"", "", s_, domainMin_, domainMax_};
    functions_ = FunctionObject<dim>::New(Dictionary::read(file), caseDir_, runTime_.startName(), common);
}

template <int dim>
bool SphSolver<dim>::rereadControlDict() {
    const std::string file = caseDir_ + "/system/controlDict";
    std::error_code ec;
    const auto stamp = fs::last_write_time(file, ec);
    if (ec || stamp == controlDictStamp_) return false;
    controlDictStamp_ = stamp;
    try {
        runTime_.modify(Dictionary::read(file));
    } catch (const FatalError& e) {
        std::cout << "Warning: " << file << " changed but cannot be used; the run goes on as before:\n"
                  << e.what() << std::endl;
        return false;
    }
    std::cout << "Re-read " << file << ": endTime " << runTime_.endTime() << ", writeInterval "
              << runTime_.writeInterval() << std::endl;
    return true;
}

template <int dim>
double SphSolver<dim>::largestSmoothingLength() const {
    if (!s_.variableH) return s_.h;
    const std::size_t n = P_.size();
    double rhoMin = s_.rho0;
#pragma omp parallel for schedule(static) reduction(min : rhoMin)
    for (std::size_t a = 0; a < n; ++a) rhoMin = std::min(rhoMin, P_.rho[a]);
    return s_.smoothingLength(rhoMin);
}

template <int dim>
void SphSolver<dim>::updateNeighbours(bool stepStart) {
    const double support = s_.support * largestSmoothingLength();
    if (stepStart && sortNext_) {
        sortNext_ = false;
    } else if (neighbours_.valid(P_, support)) {
        return;
    } else if (!stepStart) {  // inside a step: the time scheme holds stage copies in the current order
        neighbours_.build(P_, support);
        return;
    }
    scheme_->permute(neighbours_.buildSorted(P_, support));
}

template <int dim>
void SphSolver<dim>::updateEquationOfState() {
    const std::size_t n = P_.size();
    if (!s_.boundaryContinuity) {  // the boundary model takes the wall density from the fluid's pressure
#pragma omp parallel for schedule(static)
        for (std::size_t a = 0; a < n; ++a) p_[a] = s_.eos.pressure(P_.rho[a]);
        boundary_->prePass(P_, p_, neighbours_);
    }
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
        p_[a] = s_.eos.pressure(P_.rho[a]);
        c_[a] = s_.eos.soundSpeed(P_.rho[a]);
    }
}

template <int dim>
const PassOutput<dim>& SphSolver<dim>::evaluate(Rates rates) {
    updateNeighbours(false);
    updateEquationOfState();
    pass_->compute(PassInput<dim>{P_, p_, c_, neighbours_}, rates_, rates);
    fallbacks_ += rates_.fallbacks;
    return rates_;
}

template <int dim>
double SphSolver<dim>::chooseDeltaT(const StepLimits& limits, double target) const {
    const double dt = scheme_->maxDeltaT(limits, s_.h);
    // Land on the next write time (OpenFOAM's adjustTimeStep): take the rest
    // when it fits, or split the last two steps evenly.
    const double remaining = target - state_.time;
    if (remaining <= dt * (1 + 1e-9)) return remaining;
    if (remaining < 2 * dt) return 0.5 * remaining;
    return dt;
}

template <int dim>
std::string SphSolver<dim>::checkHealth() const {
    // What is wrong with particle a: 0 nothing, 1 not finite, 2 density, 3 + d outside the domain along d.
    auto problem = [&](std::size_t a) {
        if (!(P_.x[a].allFinite() && P_.u[a].allFinite() && std::isfinite(P_.rho[a]))) return 1;
        if (P_.type[a] != fluid) return 0;
        if (std::abs(P_.rho[a] / s_.rho0 - 1) > 0.3) return 2;
        const int d = outsideAlong(P_.x[a]);
        return d < 0 ? 0 : 3 + d;
    };
    const std::size_t n = P_.size();
    std::size_t a = n;  // the first failing particle in storage order
#pragma omp parallel for schedule(static) reduction(min : a)
    for (std::size_t b = 0; b < n; ++b)
        if (problem(b)) a = std::min(a, b);
    if (a == n) return {};

    // The diagnosis names the particle and its position (the step and time are in the caller's message).
    char at[96];
    if constexpr (dim == 2) std::snprintf(at, sizeof at, " at (%g %g)", P_.x[a][0], P_.x[a][1]);
    else std::snprintf(at, sizeof at, " at (%g %g %g)", P_.x[a][0], P_.x[a][1], P_.x[a][2]);
    char buf[320];
    const auto id = static_cast<long long>(P_.id[a]);
    const int what = problem(a);
    if (what == 1)
        std::snprintf(buf, sizeof buf, "non-finite value: particle %lld%s has a non-finite position, velocity or density",
                      id, at);
    else if (what == 2)
        std::snprintf(buf, sizeof buf,
                      "density out of range: fluid particle %lld%s has density %g, more than 30%% from rho0 = %g "
                      "(time step too large, or c0 too small for the flow?)",
                      id, at, P_.rho[a], s_.rho0);
    else
        std::snprintf(buf, sizeof buf,
                      "out of the domain: fluid particle %lld%s left the domain along component %d (crossed a "
                      "wall, or flew over an open face and fell: `domain { leaving escape; }` in "
                      "system/msphSchemes removes fluid that leaves it)",
                      id, at, what - 3);
    return what == 2 ? buf + momentDiagnosis(a) : std::string(buf);
}

template <int dim>
std::string SphSolver<dim>::momentDiagnosis(std::size_t a) const {
    if (!pass_->usesMomentMatrices()) return {};
    // A_a as the pass forms it (SphPass::gather: b all, self included, p scaled by h_a), over every
    // particle: the neighbour list need not hold a particle that has just blown up
    const auto hOf = [&](std::size_t b) { return s_.variableH ? s_.smoothingLength(P_.rho[b]) : s_.h; };
    const double invh_a = 1 / hOf(a);
    SymmetricMoments<dim> A;
    int count = 0;
    for (std::size_t b = 0; b < P_.size(); ++b) {
        const Vector<dim> x_ab = P_.x[a] - P_.x[b];
        const double h_ab = 0.5 * (hOf(a) + hOf(b)), r = x_ab.norm();
        if (!(r < kernel_->support() * h_ab)) continue;
        A.addOuter(P_.m[b] / P_.rho[b] * kernel_->W(r, h_ab), momentVector<dim>(x_ab, invh_a));
        ++count;
    }
    const MomentVector<dim> lambda = momentEigenvalues<dim>(A.full());
    const double rcond = lambda[dim] > 0 ? lambda[0] / lambda[dim] : 0;
    SymmetricMoments<dim> C;  // the pass's own decision (SphPass::gather)
    const bool corrected = invertMoments<dim>(A, C, s_.minReciprocalCondition);
    char buf[480];
    std::snprintf(buf, sizeof buf, "; its moment matrix has the reciprocal condition number %.3g over %d neighbours (%s)",
                  rcond, count, corrected ? "corrected" : "Shepard fall-back");
    std::string text = buf;
    if (corrected && rcond < lopsidedCondition) {
        std::snprintf(buf, sizeof buf,
                      ": a neighbourhood this lopsided makes the corrected gradient several times the lattice's, "
                      "too stiff for the time step; raise completenessCoeffs { minReciprocalCondition %g; } "
                      "(the tutorials: 0.1)",
                      s_.minReciprocalCondition);
        text += buf;
    }
    return text;
}

template <int dim>
int SphSolver<dim>::outsideAlong(const Vector<dim>& x) const {
    for (int d = 0; d < dim; ++d)
        if (x[d] < domainMin_[d] || x[d] > domainMax_[d]) return d;
    return -1;
}

template <int dim>
void SphSolver<dim>::removeEscaped() {
    if (!escape_) return;
    const std::size_t n = P_.size();
    auto outside = [&](std::size_t a) {  // a non-finite value stays a failure of the health check
        return P_.type[a] == fluid && P_.x[a].allFinite() && outsideAlong(P_.x[a]) >= 0;
    };
    std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (std::size_t a = 0; a < n; ++a) count += outside(a);
    if (count == 0) return;
    std::vector<std::size_t> kept;
    kept.reserve(n - count);
    for (std::size_t a = 0; a < n; ++a) {
        if (!outside(a)) {
            kept.push_back(a);
        } else if (escaped_ == 0) {
            std::cout << "Escaped: fluid particle " << P_.id[a] << " at (" << P_.x[a].transpose()
                      << ") left the domain at t = " << state_.time << " s and is removed (domain { leaving escape; });"
                      << " the log lines count the rest" << std::endl;
        }
    }
    // everything that carries per-particle state from step to step, in the order of P
    P_.permute(kept);
    scheme_->permute(kept);
    ParticleSet<dim>::permuteField(x0_, kept);
    ParticleSet<dim>::permuteField(u0_, kept);
    ParticleSet<dim>::permuteField(rho0_, kept);
    const std::size_t m = kept.size();
    p_.resize(m);
    c_.resize(m);
    drhodt_.resize(m);
    dudt_.resize(m);
    U_.resize(m);
    sortNext_ = true;  // the list no longer matches the particles: the next step starts with a sorted build
    escaped_ += static_cast<long>(count);
}

template <int dim>
void SphSolver<dim>::executeFunctionObjects() {
    if (!onStep && std::none_of(functions_.begin(), functions_.end(),
                                [&](const auto& f) { return f->due(state_.time, state_.step); }))
        return;  // free between samples
    // Between two steps: a list built here is the sorted build that the next step's start would
    // make (from the same positions), so that sampling never changes the run.
    updateNeighbours(true);
    updateEquationOfState();  // p from rho^{n+1}, not a stage value
    const SolverView<dim> view{P_, p_, neighbours_, s_, state_.time, state_.step};
    for (auto& f : functions_) f->execute(view);
    if (onStep) onStep(view);
}

template <int dim>
void SphSolver<dim>::write(bool carried) {
    updateNeighbours(false);
    updateEquationOfState();
    std::string name = runTime_.timeName(state_.time);
    // Never overwrite the directory of another time (a write at an arbitrary
    // time, SIGUSR1): raise the time precision, as OpenFOAM does.
    auto otherTime = [&](const std::string& n) {
        const std::string file = caseDir_ + "/" + n + "/uniform/time";
        return fs::exists(file) && Dictionary::read(file).get<double>("value") != state_.time;
    };
    while (otherTime(name) && runTime_.increasePrecision()) {
        name = runTime_.timeName(state_.time);
        std::cout << "Increased the timePrecision to " << runTime_.timePrecision() << " to distinguish time " << name
                  << " from an existing directory" << std::endl;
    }
    writeTimeDirectory<dim>(caseDir_, name, P_, p_, state_, runTime_.binary(), runTime_.writePrecision(),
                            carried ? scheme_->carried() : CarriedState<dim>{});
    sortNext_ = true;  // a run continued from this time starts with a sorted build: so does this one
    std::cout << "Writing time " << name << std::endl;
}

template <int dim>
void SphSolver<dim>::start() {
    prepare();
    loop_ = Loop{};
    loop_.wallStart = std::chrono::steady_clock::now();
    loop_.tStart = state_.time;
    loop_.stepStart = state_.step;
    loop_.nextWrite = upcomingWrite();
    executeFunctionObjects();  // at the start time too, as OpenFOAM does
}

template <int dim>
void SphSolver<dim>::prepare() {
    const std::size_t n = P_.size();
    x0_.resize(n);
    u0_.resize(n);
    rho0_.resize(n);
    p_.resize(n);
    c_.resize(n);
    drhodt_.resize(n);
    dudt_.resize(n);
    U_.resize(n);
    boundary_->correct(P_);
    updateNeighbours(true);
}

template <int dim>
double SphSolver<dim>::integrate(double target) {
    const auto deltaT = [&](const StepLimits& limits) { return chooseDeltaT(limits, target); };
    updateNeighbours(true);
    x0_ = P_.x;
    u0_ = P_.u;
    rho0_ = P_.rho;

    const double dt = scheme_->step(*this, deltaT);
    if (densityFilter_ && (state_.step + 1) % densityFilter_->interval() == 0) {
        updateNeighbours(false);
        fallbacks_ += densityFilter_->apply(P_, neighbours_);
        scheme_->stateChanged();
    }
    if (shifting_) {  // a small move of the positions: what the scheme carries stays (as DualSPHysics)
        updateNeighbours(false);
        shifting_->apply(P_, neighbours_, dt);
    }
    return dt;
}

template <int dim>
typename SphSolver<dim>::Settled SphSolver<dim>::settle(double duration, double maxMove, double damping) {
    prepare();
    // the start state by persistent id: a neighbour-list rebuild may re-sort the particles
    std::int64_t ids = 0;
    for (const std::int64_t id : P_.id) ids = std::max(ids, id + 1);
    std::vector<Vector<dim>> xStart(static_cast<std::size_t>(ids)), uStart(static_cast<std::size_t>(ids));
    for (std::size_t a = 0; a < P_.size(); ++a) {
        xStart[P_.id[a]] = P_.x[a];
        uStart[P_.id[a]] = P_.u[a];
    }
    const TimeState start = state_;
    const double tEnd = start.time + duration;
    Settled r;
    double kineticBefore = 0;
    const auto fail = [&](const std::string& why) {
        throw FatalError("settling at step " + std::to_string(r.steps) + " (pseudo-time " + std::to_string(r.duration) +
                         " s): " + why + "\nNothing was written: " + caseDir_ + "/" + runTime_.timeName(start.time) +
                         " is as it was.");
    };
    while (r.duration < duration * (1 - 1e-12)) {
        const double dt = integrate(tEnd);
        state_.time = (dt == tEnd - state_.time) ? tEnd : state_.time + dt;
        r.duration = state_.time - start.time;
        ++state_.step;  // the density filter's cycle
        ++r.steps;
        if (const std::string problem = checkHealth(); !problem.empty()) fail(problem);
        const double keep = std::exp(-damping * dt);  // 1 under kinetic damping
        double kinetic = 0, move = 0;  // summed in one order: the resets, and so the result, are the same for any thread count
        for (std::size_t a = 0; a < P_.size(); ++a) {
            if (P_.type[a] != fluid) continue;
            P_.u[a] *= keep;
            kinetic += 0.5 * P_.m[a] * P_.u[a].squaredNorm();
            move = std::max(move, (P_.x[a] - xStart[P_.id[a]]).norm());
        }
        r.largestMove = std::max(r.largestMove, move);
        if (r.largestMove > maxMove)
            fail("a fluid particle moved " + std::to_string(r.largestMove) + " m from its start, more than " +
                 std::to_string(maxMove) + " m: the fluid flows rather than settles (a column needs the gate it is "
                 "released from; settleParticles is for fluid at rest)");
        // under viscous damping the scheme's carried rates keep the velocities before the damping:
        // an O(damping dt) change of the pseudo-dynamics, none of the state it settles to
        if (damping == 0 && kinetic < kineticBefore) {  // past a maximum: start again from rest, here
            for (std::size_t a = 0; a < P_.size(); ++a)
                if (P_.type[a] == fluid) P_.u[a].setZero();
            boundary_->correct(P_);
            scheme_->stateChanged();
            if (r.resets == 0) r.firstPeak = kineticBefore;
            r.lastPeak = kineticBefore;
            ++r.resets;
            kinetic = 0;
        }
        kineticBefore = kinetic;
        r.finalKinetic = kinetic;
    }
    for (std::size_t a = 0; a < P_.size(); ++a)
        if (P_.type[a] == fluid) P_.u[a] = uStart[P_.id[a]];
    boundary_->correct(P_);
    scheme_->stateChanged();
    state_ = start;
    r.written = runTime_.timeName(start.time);
    write(false);
    return r;
}

template <int dim>
double SphSolver<dim>::firstSloshingFrequency() const {
    if (!(s_.g.norm() > 0) || P_.count(fluid) == 0) return 0;
    const Vector<dim> down = s_.g.normalized();
    double zLo = 1e300, zHi = -1e300;
    Vector<dim> lo = Vector<dim>::Constant(1e300), hi = Vector<dim>::Constant(-1e300);  // across gravity
    for (std::size_t a = 0; a < P_.size(); ++a)
        if (P_.type[a] == fluid) {
            const double z = P_.x[a].dot(down);
            zLo = std::min(zLo, z);
            zHi = std::max(zHi, z);
            lo = lo.cwiseMin(P_.x[a] - z * down);
            hi = hi.cwiseMax(P_.x[a] - z * down);
        }
    const double d = zHi - zLo + s_.dx, k = std::numbers::pi / ((hi - lo).maxCoeff() + s_.dx);
    return std::sqrt(s_.g.norm() * k * std::tanh(k * d));
}

template <int dim>
double SphSolver<dim>::upcomingWrite() const {
    return std::min(runTime_.nextWriteTime(state_.time), runTime_.endTime());
}

template <int dim>
bool SphSolver<dim>::atEnd() const {
    return !(state_.time < runTime_.endTime() * (1 - 1e-12) - 1e-300);
}

template <int dim>
void SphSolver<dim>::tuneThreads() {
    threadTuner_ = std::make_unique<ThreadTuner>(omp_get_max_threads());
    if (!threadTuner_->active()) threadTuner_.reset();
}

template <int dim>
void SphSolver<dim>::run() {
    for (const std::string& name : removeInterruptedWrites(caseDir_))
        std::cout << "Removed " << name << ": a write that an earlier run did not finish (killed?)\n";
    std::cout << "Particles: " << P_.size() << " (" << P_.count(fluid) << " fluid, " << P_.count(boundary)
              << " boundary), dx = " << s_.dx << " m, h = " << s_.h << " m, c0 = " << s_.eos.c0
              << " m/s, threads = " << omp_get_max_threads()
              << (threadTuner_ ? " (fewer while other work competes for the cores; OMP_NUM_THREADS fixes it)" : "") << "\n"
              << (warnings_.empty() ? "" : warnings_ + "\n")
              << "Starting time loop at t = " << state_.time << " s, end time " << runTime_.endTime() << " s\n"
              << std::flush;
    start();
    const SignalHandlers signals;
    while (!atEnd()) {
        if (!advance()) return;  // stopped by stopAt or a signal, which said so
        if (threadTuner_) {
            const int before = threadTuner_->threads();
            if (const int now = threadTuner_->afterStep(static_cast<double>(P_.size())); now != before)
                omp_set_num_threads(now);
            if (const std::string line = threadTuner_->takeMessage(); !line.empty()) std::cout << line << std::endl;
        }
    }

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_.wallStart).count();
    const long steps = state_.step - loop_.stepStart;
    std::printf("End: %ld steps, %zu particles, wall time %.3f s, %.4g particle-steps/s, %ld neighbour-list builds",
                steps, P_.size(), wall, loop_.particleSteps / std::max(wall, 1e-9), neighbours_.builds());
    if (escaped_ > 0) std::printf(", %ld fluid particles escaped the domain", escaped_);
    if (threadTuner_ && threadTuner_->wallFewer() > 0)
        std::printf(", %.0f%% of the wall time on fewer threads (the cores were busy)",
                    100 * threadTuner_->wallFewer() / threadTuner_->wallTuned());
    std::printf("\n");
}

template <int dim>
bool SphSolver<dim>::advance() {
    double& nextWrite = loop_.nextWrite;
    if (rereadControlDict()) nextWrite = upcomingWrite();
    const double dt = integrate(nextWrite);
    if (loop_.dtFirst == 0) loop_.dtFirst = dt;

    const double tOld = state_.time;
    state_.time = (dt == nextWrite - tOld) ? nextWrite : tOld + dt;
    state_.deltaT = dt;
    ++state_.step;
    loop_.particleSteps += static_cast<double>(P_.size());
    removeEscaped();

    std::string problem = checkHealth();
    if (problem.empty() && dt < 1e-4 * loop_.dtFirst && state_.time < nextWrite)
        problem = "collapsing time step: dt fell to " + std::to_string(dt) + " s (from " + std::to_string(loop_.dtFirst) + " s)";
    if (!problem.empty()) {
        P_.x = x0_;
        P_.u = u0_;
        P_.rho = rho0_;
        state_.time = tOld;
        --state_.step;
        write(false);  // the scheme's carried rates belong to the failed step
        throw FatalError("step " + std::to_string(state_.step + 1) + " at t = " + std::to_string(tOld) +
                         " s: " + problem + "\nThe last good state was written to " + caseDir_ + "/" +
                         runTime_.timeName(tOld), FatalError::blowUp);
    }

    executeFunctionObjects();
    const bool atWriteTime = state_.time >= nextWrite;
    const Time::StopAt stopAt = runTime_.stopAt();
    if (atWriteTime || stopSignal || writeNowSignal || stopAt == Time::StopAt::writeNow) {
        write();
        writeNowSignal = 0;
        if (atWriteTime) nextWrite = upcomingWrite();
    }
    if (!stopSignal && (stopAt == Time::StopAt::writeNow || stopAt == Time::StopAt::noWriteNow ||
                        (stopAt == Time::StopAt::nextWrite && atWriteTime))) {
        std::printf("Stopped by stopAt %s in system/controlDict at t = %.9g s (step %ld)%s\n",
                    stopAt == Time::StopAt::writeNow ? "writeNow" : stopAt == Time::StopAt::noWriteNow ? "noWriteNow" : "nextWrite",
                    state_.time, state_.step, stopAt == Time::StopAt::noWriteNow ? ", without writing" : "");
        std::fflush(stdout);
        return false;
    }
    if (stopSignal) {
        std::printf("Stopped by signal %s at t = %.9g s (step %ld); the state was written to %s/%s\n"
                    "Continue with startFrom latestTime in system/controlDict.\n",
                    stopSignal == SIGINT ? "SIGINT" : "SIGTERM", state_.time, state_.step, caseDir_.c_str(),
                    runTime_.timeName(state_.time).c_str());
        std::fflush(stdout);
        return false;
    }
    if ((state_.step - loop_.stepStart) % logInterval_ == 0) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_.wallStart).count();
        const double rate = loop_.particleSteps / std::max(wall, 1e-9);
        const double eta = wall * (runTime_.endTime() - state_.time) / std::max(state_.time - loop_.tStart, 1e-300);
        std::printf("Time = %-12.6g deltaT = %-12.4g step = %-8ld particle-steps/s = %-10.3g ETA = %.0f s",
                    state_.time, dt, state_.step, rate, eta);
        if (pass_->usesMomentMatrices() || densityFilter_)
            std::printf("  Shepard fallbacks = %ld", fallbacks_);  // particle evaluations since the last line
        if (escaped_ > 0) std::printf("  escaped = %ld", escaped_);
        std::printf("\n");
        fallbacks_ = 0;
        std::fflush(stdout);
    }
    return true;
}

template class SphSolver<2>;
template class SphSolver<3>;

}  // namespace msph
