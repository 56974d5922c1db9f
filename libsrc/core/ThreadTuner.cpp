#include "core/ThreadTuner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace msph {

ThreadTuner::CpuTimes ThreadTuner::processCpuTimes() {
    // schedstat: nanoseconds on a CPU, nanoseconds runnable but waiting, time slices
    CpuTimes t;
    std::error_code ec;
    for (std::filesystem::directory_iterator it("/proc/self/task", ec), end; !ec && it != end; it.increment(ec)) {
        std::ifstream file(it->path() / "schedstat");
        double run = 0, wait = 0;
        if (!(file >> run >> wait)) continue;  // a thread that has just exited
        t.run += run * 1e-9;
        t.wait += wait * 1e-9;
        t.valid = true;
    }
    return t;
}

double ThreadTuner::wallClock() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ThreadTuner::ThreadTuner(int maxThreads) : ThreadTuner(maxThreads, Settings{}, wallClock, processCpuTimes) {}

ThreadTuner::ThreadTuner(int maxThreads, Settings settings, std::function<double()> clock,
                         std::function<CpuTimes()> cpu)
    : maxThreads_(std::max(maxThreads, 1)), threads_(maxThreads_), s_(settings), clock_(std::move(clock)),
      cpu_(std::move(cpu)), holdLength_(s_.hold), lastChoice_(maxThreads_) {
    if (maxThreads_ < 2) return;
    const CpuTimes first = cpu_();
    // A kernel without schedstats reports no delay ever: the tuner would never see the cores busy.
    active_ = first.valid && first.run > 0;
    if (active_) startWindow(clock_());
}

void ThreadTuner::startWindow(double now) {
    windowStart_ = now;
    work_ = 0;
    steps_ = 0;
    cpuStart_ = cpu_();
}

int ThreadTuner::afterStep(double work) {
    if (!active_) return threads_;
    work_ += work;
    ++steps_;
    const double now = clock_();
    const double window = phase_ == Phase::watch ? s_.watchWindow : s_.window;
    if (steps_ >= s_.minSteps && now - windowStart_ >= window) endWindow(now);
    return threads_;
}

void ThreadTuner::endWindow(double now) {
    const CpuTimes cpu = cpu_();
    const double rate = work_ / (now - windowStart_);
    const double ran = cpu.run - cpuStart_.run, waited = cpu.wait - cpuStart_.wait;
    const int half = std::max(1, maxThreads_ / 2);
    wallTotal_ += now - windowStart_;
    if (threads_ < maxThreads_) wallFewer_ += now - windowStart_;
    switch (phase_) {
    case Phase::watch:
        if (cpu.valid && waited > s_.busyWait * ran) {
            rateAll_ = rate;
            phase_ = Phase::trial;
            threads_ = half;
        } else {
            lastChoice_ = maxThreads_;  // the cores are ours again
        }
        break;
    case Phase::trial:  // then all threads once more: the trial is compared with the mean of both sides
        rateHalf_ = rate;
        phase_ = Phase::check;
        threads_ = maxThreads_;
        break;
    case Phase::check: {
        const double all = 0.5 * (rateAll_ + rate);
        const int choice = rateHalf_ > s_.margin * all ? half : maxThreads_;
        holdLength_ = choice == lastChoice_ ? std::min(2 * holdLength_, s_.maxHold) : s_.hold;
        if (choice != lastChoice_) {
            char line[220];
            std::snprintf(line, sizeof line,
                          "Threads: %d (other work competes for the cores: %d thread%s did %.3gx the work per second "
                          "of %d); checked again after %d windows of at least %g s",
                          choice, half, half == 1 ? "" : "s", rateHalf_ / all, maxThreads_, holdLength_, s_.window);
            message_ = line;
        }
        lastChoice_ = choice;
        threads_ = choice;
        held_ = 0;
        phase_ = Phase::hold;
        break;
    }
    case Phase::hold:
        if (++held_ >= holdLength_) {
            phase_ = Phase::watch;
            threads_ = maxThreads_;
        }
        break;
    }
    startWindow(now);
}

std::string ThreadTuner::takeMessage() {
    std::string m;
    m.swap(message_);
    return m;
}

}  // namespace msph
