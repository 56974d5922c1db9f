// mSPH: how many OpenMP threads a run uses while other work shares the cores.
//
// On an idle machine every core is ours and the run keeps all its threads.
// When other processes compete for the cores, a thread that is descheduled
// holds up every barrier, and a small case on two threads runs up to 2x
// slower than on one (measured: README, Speed). The tuner watches for that
// and measures instead of guessing:
//
//   watch   all threads; at the end of each window (at least `watchWindow`
//           seconds of wall time, `window` in the other phases, and
//           `minSteps` steps) it reads how long the
//           process's threads waited for a core (the kernel's run-queue
//           delay, /proc/self/task/*/schedstat). Waiting less than
//           `busyWait` of the time they ran: the cores are ours, go on.
//           Otherwise: try
//   trial   half the threads (at least one) for one window, then
//   check   all of them for one more, and
//   hold    half the threads where their window did `margin` times the work
//           per wall second of the two windows beside it (their mean: a flow
//           whose cost per step drifts does not decide), else all of them,
//           for `hold` windows (doubling, up to `maxHold`, while the choice
//           stays the same), then watch again.
//
// Every result of the solver is bitwise the same for any thread count, so
// the tuner changes the speed only. It never runs where the user fixed the
// thread count (OMP_NUM_THREADS), nor where the kernel gives no run-queue
// delay. It knows nothing of SPH: work is whatever the caller counts.
#pragma once

#include <functional>
#include <string>

namespace msph {

class ThreadTuner {
public:
    //- Cumulative CPU time of the process's threads: running, and waiting for a core (s).
    struct CpuTimes {
        double run = 0, wait = 0;
        bool valid = false;
    };
    struct Settings {
        double window = 2.0;    // s of wall time a trial, check or hold window lasts at least (a busy machine's rate is noisy)
        double watchWindow = 0.5;  // s a watch window lasts at least (it looks for waiting; a short run can still react)
        long minSteps = 10;     // steps a window holds at least
        double busyWait = 0.1;  // run-queue delay per CPU second that means other work competes
        double margin = 1.05;   // how much faster half the threads must be to be chosen
        int hold = 8;           // windows a choice is kept before watching again
        int maxHold = 64;
    };

    //- The threads' times from /proc/self/task/*/schedstat (valid false where unreadable).
    static CpuTimes processCpuTimes();
    //- Seconds on a monotonic clock.
    static double wallClock();

    //- Up to maxThreads threads, this process's clock and CPU times, the default settings.
    explicit ThreadTuner(int maxThreads);
    ThreadTuner(int maxThreads, Settings settings, std::function<double()> clock, std::function<CpuTimes()> cpu);

    //- Whether it can work here (more than one thread, and the kernel's run-queue delay readable).
    bool active() const { return active_; }
    //- After each step, with the work done by it (e.g. particles advanced).
    //  Returns the thread count for the steps that follow.
    int afterStep(double work);
    int threads() const { return threads_; }
    //- Set when a hold starts with another thread count than the last one
    //  held: a line for the log ("" otherwise); reading clears it.
    std::string takeMessage();
    //- Wall seconds of the windows ended so far, all of them and those on fewer threads than the most.
    double wallTuned() const { return wallTotal_; }
    double wallFewer() const { return wallFewer_; }

private:
    enum class Phase { watch, trial, check, hold };
    void startWindow(double now);
    void endWindow(double now);

    int maxThreads_, threads_;
    Settings s_;
    std::function<double()> clock_;
    std::function<CpuTimes()> cpu_;
    bool active_ = false;
    Phase phase_ = Phase::watch;
    double windowStart_ = 0, work_ = 0;
    long steps_ = 0;
    CpuTimes cpuStart_;
    double rateAll_ = 0, rateHalf_ = 0;  // work per wall second of the last busy watch window, of the trial
    int held_ = 0, holdLength_ = 0, lastChoice_ = 0;
    std::string message_;
    double wallTotal_ = 0, wallFewer_ = 0;
};

}  // namespace msph
