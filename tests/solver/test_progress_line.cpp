// The time loop's progress line (issue 29 Deliver 4): the step of all, the
// simulated time, the wall time, the time left at the run's pace, and with
// a cardiac period the cycle of all and the wall time a cycle takes.
#include <gtest/gtest.h>

#include "solver/time_stepper.hpp"

namespace tunica::testing {
namespace {

using solver::progress_line;

TEST(ProgressLine, ShowsTheStepTheTimeAndTheTimeLeft) {
  EXPECT_EQ(progress_line(3, 5, 0.003, 1.2, 3, 5), "step 3/5 t = 0.003 s, 1.2 s elapsed, 0.8 s left");
  // A resumed run: its pace from the steps it made, here 2 in 1.2 s.
  EXPECT_EQ(progress_line(3, 5, 0.003, 1.2, 2, 4), "step 3/5 t = 0.003 s, 1.2 s elapsed, 1.2 s left");
}

TEST(ProgressLine, WithAPeriodShowsTheCycleAndItsWallTime) {
  // 1500 of 2000 steps of 1 ms in 750 s: 0.5 s a step, 250 s left, 500 s a cycle.
  EXPECT_EQ(progress_line(1500, 2000, 1.5, 750, 1500, 2000, 1.0, 1e-3),
            "step 1500/2000 t = 1.5 s (cycle 2/2), 12 min 30 s elapsed, 4 min 10 s left, 8 min 20 s a cycle");
  // The step that ends a cycle belongs to it.
  EXPECT_NE(progress_line(1000, 2000, 1.0, 500, 1000, 2000, 1.0, 1e-3).find("(cycle 1/2)"), std::string::npos);
  EXPECT_NE(progress_line(1, 2000, 1e-3, 0.5, 1, 2000, 1.0, 1e-3).find("(cycle 1/2)"), std::string::npos);
}

}  // namespace
}  // namespace tunica::testing
