// ThreadTuner: the thread count follows the measured work rate while other
// work competes for the cores, and never changes while the cores are ours.
// A simulated machine: each step advances the clock by the step's time on
// the current thread count, and the threads' run-queue delay by `waitPerRun`
// of the CPU time they ran.
#include "core/ThreadTuner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace {

using msph::ThreadTuner;

struct Machine {
    std::map<int, double> stepTime;  // s per step on that many threads
    double waitPerRun = 0;           // run-queue delay per CPU second
    double drift = 1;                // the step's cost is multiplied by this every second (a flow that changes)
    double now = 0, run = 1, wait = 0;  // a process has run before it tunes
    bool schedstats = true;

    ThreadTuner tuner(int maxThreads) {
        ThreadTuner::Settings s;
        s.window = 1.0;
        s.watchWindow = 1.0;
        s.minSteps = 10;
        s.hold = 4;
        s.maxHold = 16;
        return ThreadTuner(maxThreads, s, [this] { return now; },
                           [this] { return ThreadTuner::CpuTimes{run, wait, schedstats}; });
    }
    //- Steps the tuner for `seconds` of simulated wall time; the thread count of each step.
    std::vector<int> steps(ThreadTuner& t, double seconds) {
        std::vector<int> threads;
        for (const double end = now + seconds; now < end;) {
            const int n = t.threads();
            const double dt = stepTime.at(n) * std::pow(drift, now);
            now += dt;
            run += n * dt;
            wait += waitPerRun * n * dt;
            threads.push_back(n);
            t.afterStep(1000);
        }
        return threads;
    }
};

double shareOn(const std::vector<int>& threads, int n) {
    long count = 0;
    for (int t : threads) count += t == n;
    return static_cast<double>(count) / static_cast<double>(threads.size());
}

}  // namespace

TEST(ThreadTuner, KeepsEveryThreadWhileTheCoresAreFree) {
    Machine m{{{1, 0.02}, {2, 0.05}}, 0.02};  // even where one thread would be faster: nothing competes
    ThreadTuner t = m.tuner(2);
    ASSERT_TRUE(t.active());
    EXPECT_EQ(shareOn(m.steps(t, 100), 2), 1.0);
    EXPECT_EQ(t.takeMessage(), "");
    EXPECT_EQ(t.wallFewer(), 0);
}

TEST(ThreadTuner, RunsOnOneThreadWhereTheBusyCoresMakeOneFaster) {
    Machine m{{{1, 0.02}, {2, 0.04}}, 0.8};  // two threads sharing two cores with two other processes
    ThreadTuner t = m.tuner(2);
    const std::vector<int> threads = m.steps(t, 200);
    // watch (1 s on two), trial (1 s on one), check (1 s on two), then holds of 4, 8, 16, 16...
    // windows on one, each followed by a watch window on two, a trial on one and a check on two
    EXPECT_GT(shareOn(threads, 1), 0.8);
    EXPECT_LT(shareOn(threads, 1), 0.95) << "it must look again at two threads now and then";
    EXPECT_NE(t.takeMessage().find("Threads: 1"), std::string::npos);
    EXPECT_EQ(t.takeMessage(), "") << "a message is given once";
    EXPECT_GT(t.wallFewer(), 0.8 * t.wallTuned());
}

TEST(ThreadTuner, KeepsEveryThreadWhereTheyAreFasterThoughTheCoresAreBusy) {
    Machine m{{{1, 0.05}, {2, 0.03}}, 0.8};
    ThreadTuner t = m.tuner(2);
    const std::vector<int> threads = m.steps(t, 200);
    EXPECT_GT(shareOn(threads, 2), 0.85);
    EXPECT_EQ(t.takeMessage(), "") << "two threads were kept: nothing to say";
}

TEST(ThreadTuner, GoesBackToEveryThreadWhenTheOtherWorkEnds) {
    Machine m{{{1, 0.02}, {2, 0.04}}, 0.8};
    ThreadTuner t = m.tuner(2);
    m.steps(t, 30);
    m.waitPerRun = 0;  // the other work ended: two threads are now faster
    m.stepTime = {{1, 0.02}, {2, 0.011}};
    const std::vector<int> later = m.steps(t, 100);
    // at most one hold (16 windows) and a trial before watching sees the cores free
    EXPECT_GT(shareOn(later, 2), 0.75);
    EXPECT_EQ(t.threads(), 2);
}

TEST(ThreadTuner, ACostPerStepThatFallsDoesNotDecide) {
    // both thread counts equally fast, each step 10% cheaper than a second before: the trial's
    // window does 11% more work per second than the one before it, but no more than the mean
    // of the windows before and after it
    Machine m{{{1, 0.04}, {2, 0.04}}, 0.8};
    m.drift = 0.9;
    ThreadTuner t = m.tuner(2);
    const std::vector<int> threads = m.steps(t, 30);
    EXPECT_GT(shareOn(threads, 2), 0.8);
    EXPECT_EQ(t.takeMessage(), "");
}

TEST(ThreadTuner, HalvesTheThreadsOnALargerMachine) {
    Machine m{{{4, 0.02}, {8, 0.04}}, 0.5};
    ThreadTuner t = m.tuner(8);
    const std::vector<int> threads = m.steps(t, 100);
    EXPECT_GT(shareOn(threads, 4), 0.8);
    EXPECT_EQ(shareOn(threads, 1), 0.0);
}

TEST(ThreadTuner, WaitsForAWholeWindowOfSteps) {
    // steps of 0.5 s: a window needs 10 of them (5 s), not 1 s
    Machine m{{{1, 0.25}, {2, 0.5}}, 0.8};
    ThreadTuner t = m.tuner(2);
    const std::vector<int> threads = m.steps(t, 4.9);
    EXPECT_EQ(shareOn(threads, 2), 1.0);
    m.steps(t, 0.2);
    EXPECT_EQ(t.threads(), 1) << "the trial starts after 10 steps";
}

TEST(ThreadTuner, StaysOffWithoutRunQueueDelaysOrASecondThread) {
    Machine m{{{1, 0.02}, {2, 0.04}}, 0.8};
    m.schedstats = false;
    EXPECT_FALSE(m.tuner(2).active());
    m.schedstats = true;
    ThreadTuner one = m.tuner(1);
    EXPECT_FALSE(one.active());
    EXPECT_EQ(shareOn(m.steps(one, 10), 1), 1.0);
}

TEST(ThreadTuner, ReadsThisProcesssRunQueueDelays) {
    const ThreadTuner::CpuTimes t = ThreadTuner::processCpuTimes();
    if (!t.valid) GTEST_SKIP() << "no /proc/self/task/*/schedstat here";
    EXPECT_GT(t.run, 0);
    EXPECT_GE(t.wait, 0);
    volatile double x = 0;
    for (int i = 0; i < 20000000; ++i) x = x + 1e-9;
    EXPECT_GT(ThreadTuner::processCpuTimes().run, t.run) << "a busy loop must add CPU time";
}
