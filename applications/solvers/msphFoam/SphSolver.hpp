// mSPH: the msphFoam solver loop (weakly compressible SPH).
//
// read case -> construct models -> each step: rebuild the neighbour list (and
// re-sort the particles) when its skin is used up -> the time scheme's stages,
// each asking evaluate() for the rates at the current state (boundary
// pre-pass, equation of state, passes) -> density filter every n steps ->
// health check -> function objects (with p from rho^{n+1}) -> write at write
// times. Every user of the neighbour list first asks whether it is still
// valid for the current positions; inside a step a rebuild keeps the order.
#pragma once

#include "core/Dictionary.hpp"
#include "core/ThreadTuner.hpp"
#include "core/Time.hpp"
#include "particles/ParticleIO.hpp"
#include "interaction/InteractionPass.hpp"
#include "particles/SphModels.hpp"
#include "timeSchemes/TimeScheme.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace msph {

template <int dim>
class SphSolver final : public TimeIntegrable<dim> {
public:
    //- Reads the case; the libraries of controlDict must be loaded already.
    SphSolver(const std::string& caseDir, const Dictionary& controlDict);

    //- Run to endTime: start(), then advance() until endTime, a stopAt or a
    //  signal, with the log and the End line. A failed health check writes
    //  the last good state, then throws FatalError with the diagnosis.
    void run();

    //- What the time loop needs before its first step: storage, the
    //  boundary's state, the neighbour list, the function objects at the
    //  start time. Quiet; run() calls it, benchmarks drive the loop themselves.
    void start();
    //- Whether the run has reached endTime.
    bool atEnd() const;
    //- One step of the time loop (neighbours, the time scheme's stages,
    //  density filter, shifting, health check, function objects, writes, the
    //  log line). Returns false where stopAt or a signal ended the run.
    bool advance();

    const ParticleSet<dim>& particles() const { return P_; }
    const std::vector<double>& pressure() const { return p_; }
    const SphSettings<dim>& settings() const { return s_; }
    double time() const { return state_.time; }
    long steps() const { return state_.step; }
    long neighbourBuilds() const { return neighbours_.builds(); }

    //- What settle() did.
    struct Settled {
        double duration = 0;        // pseudo-time [s]
        long steps = 0, resets = 0; // steps, and kinetic-damping resets (the fluid's velocities zeroed)
        double firstPeak = 0, lastPeak = 0;  // the fluid's kinetic energy at the first and the last reset [J]
        double finalKinetic = 0;    // the fluid's kinetic energy after the last step [J]
        double largestMove = 0;     // the largest fluid displacement [m]
        std::string written;        // the time directory written
    };
    //- Dynamic relaxation of the start state (settleParticles): the case's own scheme, models and
    //  time step for `duration` of pseudo-time with kinetic damping (every fluid velocity zeroed
    //  whenever the fluid's kinetic energy has passed a maximum) where `damping` is 0, else with
    //  viscous damping (every fluid velocity multiplied by exp(-damping dt) after each step, no
    //  resets: critical for a mode of angular frequency damping / 2), then the initial velocities
    //  restored and the start time directory rewritten with the settled positions and densities;
    //  time, step count and function objects untouched. Throws FatalError, writing nothing, where
    //  a fluid particle moves more than `maxMove` (the fluid flows instead of settling) or the
    //  health check fails.
    Settled settle(double duration, double maxMove, double damping = 0);
    //- omega_1 [1/s] of the first sloshing mode of a rectangular basin of the fluid's size,
    //  omega_1^2 = |g| k tanh(k d), k = pi / L (L the largest side of the fluid's bounding box
    //  across gravity, d its extent along gravity, each + dx); 0 without gravity or fluid.
    double firstSloshingFrequency() const;

    //- Let run() choose the thread count while other work competes for the
    //  cores (core/ThreadTuner.hpp); msphFoam does where OMP_NUM_THREADS is unset.
    void tuneThreads();

    //- Called after every step (tests use it to sample).
    std::function<void(const SolverView<dim>&)> onStep;

    // TimeIntegrable
    ParticleSet<dim>& particles() override { return P_; }
    const PassOutput<dim>& evaluate(Rates rates = Rates::all) override;
    void correct() override { boundary_->correct(P_); }

private:
    void readSchemes(const Dictionary& schemes);
    void readFunctionObjects();
    //- Re-reads system/controlDict when it changed since it was last read
    //  (endTime, writeInterval, stopAt; OpenFOAM's runTimeModifiable); an
    //  unusable edit is reported and ignored. Returns whether it changed.
    bool rereadControlDict();
    //- Make the neighbour list hold every pair within the support now;
    //  `stepStart` (or between two steps): a rebuild may also re-sort the particles.
    void updateNeighbours(bool stepStart);
    double largestSmoothingLength() const;
    //- Storage, the boundary's state and the neighbour list for a first step (start() and settle()).
    void prepare();
    //- One step of the state to at most `target` (the neighbour list, the time scheme's stages,
    //  the density filter, shifting); the time itself is the caller's. Returns dt.
    double integrate(double target);
    //- The next write time after now, at most endTime.
    double upcomingWrite() const;
    //- p and c of every particle, after the boundary model's pre-pass where it has one.
    void updateEquationOfState();
    double chooseDeltaT(const StepLimits& limits, double target) const;
    std::string checkHealth() const;
    //- For a corrected case, what a density failure's particle a had of a neighbourhood: its moment
    //  matrix's reciprocal condition number, and a hint where it was corrected that lopsided.
    std::string momentDiagnosis(std::size_t a) const;
    //- The first axis along which x lies outside the domain, or -1.
    int outsideAlong(const Vector<dim>& x) const;
    //- With `domain { leaving escape; }`: removes the fluid particles outside
    //  the domain (from everything that holds per-particle state).
    void removeEscaped();
    void executeFunctionObjects();
    //- The state as a time directory; `carried`: with the time scheme's carried state.
    void write(bool carried = true);

    std::string caseDir_;
    std::filesystem::file_time_type controlDictStamp_{};
    Time runTime_;
    SphSettings<dim> s_;
    long logInterval_ = 100;
    std::string warnings_;  // printed at the start: the lattice (LatticeStability.hpp), the correction's threshold
    Vector<dim> domainMin_, domainMax_;
    bool escape_ = false;       // fluid leaving the domain is removed, not a failure
    long escaped_ = 0;          // fluid particles removed so far in this run

    std::unique_ptr<InteractionPass<dim>> pass_;
    std::unique_ptr<SmoothingKernel> kernel_;  // the case's kernel, for the health check's diagnosis
    std::unique_ptr<TimeScheme<dim>> scheme_;
    std::unique_ptr<BoundaryModel<dim>> boundary_;
    std::unique_ptr<DensityFilter<dim>> densityFilter_;
    std::unique_ptr<ParticleShifting<dim>> shifting_;
    long fallbacks_ = 0;        // ill-conditioned moment matrices since the last log line
    bool sortNext_ = true;      // re-sort at the next step start (after a write: restarts reproduce the order)
    std::vector<std::unique_ptr<FunctionObject<dim>>> functions_;
    std::unique_ptr<ThreadTuner> threadTuner_;

    struct Loop {                     // what the time loop keeps between steps
        std::chrono::steady_clock::time_point wallStart;
        double tStart = 0;
        long stepStart = 0;
        double particleSteps = 0;     // the particle count can fall (domain { leaving escape; })
        double nextWrite = 0;
        double dtFirst = 0;
    } loop_;

    ParticleSet<dim> P_;
    TimeState state_;
    NeighbourList<dim> neighbours_;
    std::vector<Vector<dim>> x0_, u0_;  // state n, restored when a step fails
    std::vector<double> rho0_;
    std::vector<double> p_, c_, drhodt_;
    std::vector<Vector<dim>> dudt_, U_;
    PassOutput<dim> rates_{drhodt_, dudt_, U_};
};

extern template class SphSolver<2>;
extern template class SphSolver<3>;

}  // namespace msph
