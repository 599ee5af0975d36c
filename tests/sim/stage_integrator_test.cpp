// sim/src/integrator/stage_integrator.cpp: the stage's own driver of SimTK::CPodes integrates
// exactly as Simbody's CPodesIntegrator with the settings the stage used to give it, to the bit
// (the run constants were tuned on that motion; BENCHMARKS.md, session 21).
#include "integrator/stage_integrator.hpp"

#include <gtest/gtest.h>

#include "model/human_system.hpp"
#include "run_test_shot.hpp"
#include "sim_test_support.hpp"

namespace athletics::sim {
namespace {

using namespace SimTK;

// The first 0.3 s of a running start at 4 m/s (a stance, the push-off, a flight: contact made and
// broken), with the controllers' state frozen (no update()), integrated by each to the same
// report times.
TEST(StageIntegrator, IntegratesAsCPodesIntegratorToTheBit) {
  // Heading 30°: the start quaternion is not exactly of unit length, so both project it.
  const Shot shot = run_testing::runShot("stage_integrator", 0.3,
                                         "    start: {position: [0, 0], heading: 30, speed: 4.0}\n"
                                         "    choreography:\n"
                                         "      - {time: 0, speed: 4.0, heading: 30, ramp: 0}\n",
                                         "", true);
  ShotSystem system(shot, testing_support::sourceDir());
  const State start = system.makeInitialState();

  CPodesIntegrator reference(system.system(), CPodes::BDF, CPodes::Newton);
  reference.setOrderLimit(2);
  reference.setAccuracy(shot.sim.accuracy);
  reference.setReturnEveryInternalStep(false);
  reference.initialize(start);
  StageIntegrator own(system.system(), shot.sim.accuracy, 2, shot.sim.newtonConvergence);
  own.initialize(start);

  for (int tick = 1; tick <= 72; ++tick) {  // 240 Hz
    const double t = tick / 240.0;
    while (reference.getTime() < t - 1e-12) reference.stepTo(t);
    own.stepTo(t);
    ASSERT_EQ(own.getTime(), reference.getTime());
    const Vector& a = own.getState().getY();
    const Vector& b = reference.getState().getY();
    ASSERT_EQ(a.size(), b.size());
    for (int i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "y[" << i << "] at t = " << t;
  }
  EXPECT_EQ(own.stepsTaken(), reference.getNumStepsTaken());
  EXPECT_EQ(own.errorTestFailures(), reference.getNumErrorTestFailures());
  EXPECT_EQ(own.stepsTaken() + own.errorTestFailures() + own.convergenceFailures(), reference.getNumStepsAttempted());
  EXPECT_GT(own.stepsTaken(), 50);  // a real run through contact, not a few steps
}

// A restart (initialize again, as the stage does after a failed step) begins afresh from the state
// given and keeps counting.
TEST(StageIntegrator, RestartsFromTheStateItIsGiven) {
  const Shot shot = run_testing::straightRunShot("stage_integrator_restart", 4.0, 0.2, true);
  ShotSystem system(shot, testing_support::sourceDir());
  StageIntegrator integrator(system.system(), shot.sim.accuracy, 2, shot.sim.newtonConvergence);
  integrator.initialize(system.makeInitialState());
  integrator.stepTo(0.05);
  const int steps = integrator.stepsTaken();
  ASSERT_GT(steps, 0);
  const State resume = integrator.getState();
  integrator.initialize(resume);
  EXPECT_EQ(integrator.getTime(), 0.05);
  EXPECT_EQ(integrator.stepsTaken(), steps);
  integrator.stepTo(0.1);
  EXPECT_GT(integrator.stepsTaken(), steps);
  EXPECT_NEAR(integrator.getTime(), 0.1, 1e-12);
}

// The shot's sim.newton_convergence reaches CPodes: a looser coefficient stops the Newton
// iterations sooner, so the same 0.3 s of running takes other evaluations (BENCHMARKS.md, session 24).
TEST(StageIntegrator, TheNewtonCoefficientChangesTheWork) {
  const Shot shot = run_testing::straightRunShot("stage_integrator_newton", 4.0, 0.3, true);
  ShotSystem system(shot, testing_support::sourceDir());
  const State start = system.makeInitialState();
  const auto evaluations = [&](double coefficient) {
    StageIntegrator integrator(system.system(), shot.sim.accuracy, 2, coefficient);
    integrator.initialize(start);
    integrator.stepTo(0.3);
    return integrator.evaluations();
  };
  const int strict = evaluations(0.01), loose = evaluations(0.1);
  EXPECT_GT(strict, 0);
  EXPECT_NE(strict, loose);
  EXPECT_EQ(strict, evaluations(0.01));  // and the same coefficient the same work
}

}  // namespace
}  // namespace athletics::sim
