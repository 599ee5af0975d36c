#include "integrator/stage_integrator.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace athletics::sim {

using namespace SimTK;

StageIntegrator::StageIntegrator(const MultibodySystem& system, double accuracy, int orderLimit, double newtonConvergence)
    : system_(system), accuracy_(accuracy), orderLimit_(orderLimit), newtonConvergence_(newtonConvergence) {}

void StageIntegrator::initialize(const State& state) {
  stepsBefore_ = stepsTaken();
  errorFailuresBefore_ = errorTestFailures();
  convergenceFailuresBefore_ = convergenceFailures();
  // As Simbody's IntegratorRep::initialize(): the state projected onto its constraints (the
  // pelvis's unit quaternion) whatever its error, realized, its auto-update discrete variables
  // taken up; then CPodes set up as CPodesIntegrator's methodInitialize() does.
  state_ = state;
  if (state_.getNZ() > 0) SimTK_THROW1(Exception::Cant, "the stage's integrator sets no z (the system has none)");
  system_.realize(state_, Stage::Position);
  Vector noErrorEstimate;
  system_.projectQ(state_, noErrorEstimate, ProjectOptions(constraintTolerance())
                                         .setOption(ProjectOptions::ForceProjection)
                                         .setOption(ProjectOptions::ForceFullNewton),
                   projectResults_);
  system_.realize(state_, Stage::Acceleration);
  state_.autoUpdateDiscreteVariables();
  state_.updTime() = state_.getTime();  // (invalidates the cache, so that it is realized with them)
  system_.realize(state_, Stage::Acceleration);
  work_ = state_;
  cpodes_ = std::make_unique<CPodes>(CPodes::ExplicitODE, CPodes::BDF, CPodes::Newton);
  cpodes_->setMaxOrd(orderLimit_);
  Real absoluteTolerance = accuracy_ / 10;
  if (cpodes_->init(*this, state_.getTime(), Vector(state_.getY()), Vector(state_.getYDot()), CPodes::ScalarScalar, accuracy_,
                    &absoluteTolerance) != CPodes::Success)
    SimTK_THROW1(Exception::Cant, "CPodes could not be initialised");
  cpodes_->lapackDense(state_.getNY());
  cpodes_->setNonlinConvCoef(newtonConvergence_);
  cpodes_->projDefine();
  cpodes_->rootInit(0);
}

void StageIntegrator::setTimeAndY(State& state, Real t, const Vector& y) const {
  // Only what differs is set, so that what depends on the rest stays realized: a new time or q
  // invalidates Stage::Position and on, a new u only Stage::Velocity and on. CPodes'
  // difference-quotient Jacobian changes one element of y per evaluation, so its u columns
  // need no new position kinematics or contact geometry. Same values either way.
  if (state.getTime() != t) state.updTime() = t;
  const SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
  const Vector& q = matter.getQ(state);
  const Vector& u = matter.getU(state);
  const int nq = state.getNQ();
  const auto differs = [&y](const Vector& now, int first, int yFirst, int count) {  // -0.0 is not 0.0 here
    for (int k = 0; k < count; ++k) {
      const Real a = now[first + k], b = y[yFirst + k];
      if (a != b || std::signbit(a) != std::signbit(b)) return true;
    }
    return false;
  };
  for (MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
    const MobilizedBody& body = matter.getMobilizedBody(b);
    const int q0 = body.getFirstQIndex(state), u0 = body.getFirstUIndex(state);
    const int bodyQ = body.getNumQ(state), bodyU = body.getNumU(state);
    if (differs(q, q0, q0, bodyQ)) body.setQFromVector(state, y(q0, bodyQ));
    if (differs(u, u0, nq + u0, bodyU)) body.setUFromVector(state, y(nq + u0, bodyU));
  }
}

int StageIntegrator::explicitODE(Real t, const Vector& y, Vector& ydot) const {
  ++evaluations_;
  try {
    setTimeAndY(work_, t, y);
    system_.realize(work_, Stage::Acceleration);
  } catch (...) {
    return CPodes::RecoverableError;  // as CPodesIntegrator: CPodes retries with a smaller step
  }
  ydot = work_.getYDot();
  return CPodes::Success;
}

int StageIntegrator::project(Real t, const Vector& y, Vector& correction, Real, Vector& error) const {
  // After each step: the pelvis's quaternion back to unit length (the system has no other
  // constraints) where its error exceeds the constraint tolerance, the error estimate's q part
  // with it; as CPodesIntegrator's localProjectQAndQErrEstNoThrow().
  try {
    setTimeAndY(work_, t, y);
    system_.realize(work_, Stage::Position);
    Vector qError = error(0, work_.getNQ());
    ProjectResults results;
    system_.projectQ(work_, qError,
                     ProjectOptions(constraintTolerance()).setOption(ProjectOptions::LocalOnly).setOption(ProjectOptions::DontThrow),
                     results);
    if (results.getExitStatus() != ProjectResults::Succeeded) return CPodes::RecoverableError;
    error(0, work_.getNQ()) = qError;
  } catch (...) {
    return CPodes::RecoverableError;
  }
  correction = work_.getY() - y;
  return CPodes::Success;
}

void StageIntegrator::stepTo(double time) {
  // As CPodesIntegrator::stepTo() in its Normal mode: the discrete variables updated before
  // time advances; CPodes steps past `time` and interpolates back to it; the returned state is
  // the interpolated one (with the advanced state's discrete variables), projected.
  work_.autoUpdateDiscreteVariables();
  Real reached = state_.getTime();
  Vector y(state_.getY()), ydot(state_.getNY());
  const int result = cpodes_->step(time, &reached, y, ydot, CPodes::Normal);
  const auto keep = [&](Real t) {  // the state at t (interpolated, or where CPodes stopped)
    state_ = work_;
    setTimeAndY(state_, t, y);
    system_.realize(state_, Stage::Position);
    Vector noErrorEstimate;
    system_.projectQ(state_, noErrorEstimate, ProjectOptions(constraintTolerance()).setOption(ProjectOptions::LocalOnly),
                     projectResults_);
    system_.realize(state_, Stage::Velocity);
  };
  if (result == CPodes::TooClose) return;  // `time` is where the state already is
  if (result == CPodes::TooMuchWork) {     // its internal step limit in one call: progress kept, call again
    if (reached > state_.getTime()) keep(reached);
    return;
  }
  if (result < 0) {
    // The step failed: the state is the last one CPodes accepted, so that a restart
    // (initialize()) goes on from there.
    if (reached > state_.getTime()) keep(reached);
    char* name = cpodes_->getReturnFlagName(result);
    const std::string reason = std::string("CPodes: ") + (name ? name : "failure " + std::to_string(result));
    std::free(name);
    SimTK_THROW1(Exception::Cant, reason);
  }
  keep(reached);
}

int StageIntegrator::stepsTaken() const {
  int n = 0;
  if (cpodes_) cpodes_->getNumSteps(&n);
  return stepsBefore_ + n;
}

int StageIntegrator::errorTestFailures() const {
  int n = 0;
  if (cpodes_) cpodes_->getNumErrTestFails(&n);
  return errorFailuresBefore_ + n;
}

int StageIntegrator::convergenceFailures() const {
  int n = 0;
  if (cpodes_) cpodes_->getNumNonlinSolvConvFails(&n);
  return convergenceFailuresBefore_ + n;
}

}  // namespace athletics::sim
