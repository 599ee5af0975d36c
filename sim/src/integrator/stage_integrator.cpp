#include "integrator/stage_integrator.hpp"

#include <string>

namespace athletics::sim {

using namespace SimTK;

namespace {
// CPodesIntegrator's (Simbody 3.7) fixed choice; CPodes' own default is 0.1. Measured with 0.1
// (BENCHMARKS.md, session 21): a third fewer evaluations, but other motion, and the stops of the
// acceptance test and of track_run then fall.
constexpr double kNewtonConvergenceCoefficient = 0.01;
}  // namespace

StageIntegrator::StageIntegrator(const MultibodySystem& system, double accuracy, int orderLimit)
    : system_(system), accuracy_(accuracy), orderLimit_(orderLimit) {}

void StageIntegrator::initialize(const State& state) {
  stepsBefore_ = stepsTaken();
  errorFailuresBefore_ = errorTestFailures();
  convergenceFailuresBefore_ = convergenceFailures();
  state_ = state;
  system_.realize(state_, Stage::Acceleration);
  work_ = state_;
  // The same calls, in the same order, as CPodesIntegrator's methodInitialize().
  cpodes_ = std::make_unique<CPodes>(CPodes::ExplicitODE, CPodes::BDF, CPodes::Newton);
  cpodes_->setMaxOrd(orderLimit_);
  Real absoluteTolerance = accuracy_ / 10;
  if (cpodes_->init(*this, state_.getTime(), Vector(state_.getY()), Vector(state_.getYDot()), CPodes::ScalarScalar, accuracy_,
                    &absoluteTolerance) != CPodes::Success)
    SimTK_THROW1(Exception::Cant, "CPodes could not be initialised");
  cpodes_->lapackDense(state_.getNY());
  cpodes_->setNonlinConvCoef(kNewtonConvergenceCoefficient);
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
  const auto differs = [&y](const Vector& now, int first, int yFirst, int count) {
    for (int k = 0; k < count; ++k)
      if (now[first + k] != y[yFirst + k]) return true;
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
  // constraints), its error estimate with it; as CPodesIntegrator's local projection.
  try {
    setTimeAndY(work_, t, y);
    system_.realize(work_, Stage::Position);
    Vector qError = error(0, work_.getNQ());
    ProjectResults results;
    system_.projectQ(work_, qError, ProjectOptions(accuracy_).setOption(ProjectOptions::LocalOnly), results);
    error(0, work_.getNQ()) = qError;
  } catch (...) {
    return CPodes::RecoverableError;
  }
  correction = work_.getY() - y;
  return CPodes::Success;
}

void StageIntegrator::stepTo(double time) {
  Real reached = 0;
  Vector y(state_.getY()), ydot(state_.getYDot());
  const int result = cpodes_->step(time, &reached, y, ydot, CPodes::Normal);
  if (result < 0) SimTK_THROW1(Exception::Cant, std::string("CPodes: ") + cpodes_->getReturnFlagName(result));
  setTimeAndY(state_, reached, y);
  system_.realize(state_, Stage::Velocity);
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
