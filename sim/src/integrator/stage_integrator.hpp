// The sim stage's integrator: SimTK::CPodes (BDF, Newton iteration, dense direct solver) driven
// by the stage itself instead of through SimTK::CPodesIntegrator, with the same settings, so the
// motion is the same to the bit (BENCHMARKS.md, session 21). Owning the driver is what lets
// the stage choose what CPodesIntegrator fixes: here, what each of CPodes' evaluations of
// ẏ = f(t, y) has to realize again (setTimeAndY); next, the Newton convergence coefficient and
// a Jacobian of its own.
#pragma once

#include <Simbody.h>

#include <memory>

namespace athletics::sim {

class StageIntegrator : public SimTK::CPodesSystem {
 public:
  // accuracy: CPodes' relative tolerance (its absolute one is a tenth of it, as
  // CPodesIntegrator's); orderLimit: the highest BDF order; newtonConvergence: CPodes' Newton
  // convergence coefficient (the shot's sim.newton_convergence).
  StageIntegrator(const SimTK::MultibodySystem& system, double accuracy, int orderLimit, double newtonConvergence);
  StageIntegrator(const StageIntegrator&) = delete;  // CPodes holds a reference to it
  StageIntegrator& operator=(const StageIntegrator&) = delete;

  // (Re)starts from this state: order 1, a new Jacobian and step size. Counts carry on.
  void initialize(const SimTK::State& state);
  // Integrates to `time` (CPodes interpolates back from its last internal step) and realizes the
  // state there to Stage::Velocity. It may stop short, with the state where CPodes stopped (its
  // limit of internal steps per call): call again. Throws SimTK::Exception::Base if CPodes fails,
  // with the state at the last step it accepted.
  void stepTo(double time);
  const SimTK::State& getState() const { return state_; }
  double getTime() const { return state_.getTime(); }

  // Work so far, over every initialize(): internal steps, those that failed CPodes' error test
  // or its Newton iteration, and evaluations of f (the difference-quotient Jacobian's included).
  int stepsTaken() const;
  int errorTestFailures() const;
  int convergenceFailures() const;
  int evaluations() const { return evaluations_; }

  // SimTK::CPodesSystem: what CPodes calls.
  int explicitODE(SimTK::Real t, const SimTK::Vector& y, SimTK::Vector& ydot) const override;
  int project(SimTK::Real t, const SimTK::Vector& y, SimTK::Vector& correction, SimTK::Real epsProjection,
              SimTK::Vector& error) const override;

 private:
  // Sets t and y in `state`, only where they differ from its values (explicitODE()). q and u go
  // through MobilizedBody's setters, compiled in the library: State::updY()'s header-inline code,
  // compiled here, crashed in its bookkeeping of what depends on y (ListOfDependents), as
  // State::updU() did for human_system.cpp's setStartVelocity. The time goes through
  // State::updTime(), whose inline code only marks the stages invalid.
  void setTimeAndY(SimTK::State& state, SimTK::Real t, const SimTK::Vector& y) const;
  // Simbody's default constraint tolerance: a tenth of the accuracy.
  double constraintTolerance() const { return accuracy_ / 10; }

  const SimTK::MultibodySystem& system_;
  double accuracy_;
  int orderLimit_;
  double newtonConvergence_;
  std::unique_ptr<SimTK::CPodes> cpodes_;
  SimTK::State state_;          // at the last stepTo()
  mutable SimTK::State work_;   // CPodes' evaluations
  mutable int evaluations_ = 0;
  mutable SimTK::ProjectResults projectResults_;
  int stepsBefore_ = 0, errorFailuresBefore_ = 0, convergenceFailuresBefore_ = 0;  // of earlier initialize()s
};

}  // namespace athletics::sim
