// Gait analysis of a recorded run (`athletics inspect --gait`, `--phase-plot`): stance,
// flight, step and stride figures derived from the ground force on each foot, not from the
// controller's state names, so the report measures what the feet did whatever the controller
// believed. Pure arithmetic on plain arrays; the CLI extracts the arrays from a sim cache.
// Definitions (docs/gait.md):
// - A foot is in stance while the vertical ground force on it exceeds `forceThreshold`;
//   touchdown and liftoff are the threshold crossings, linearly interpolated between samples.
// - A step runs from one foot's touchdown to the next touchdown, which must be the other
//   foot's; flight = that touchdown − the first foot's liftoff (negative: double support).
// - Lengths are horizontal distances between touchdown points measured along the direction of
//   travel, the direction of the mean horizontal COM velocity over the step (or stride); the
//   step width is their distance across it.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace athletics::gait {

enum Foot { kLeft = 0, kRight = 1 };
const char* footName(int foot);  // "left", "right"

struct GaitInput {
  std::vector<double> time;                      // [n] s, increasing
  std::array<std::vector<double>, 2> force;      // [foot][n] N, vertical ground force on the foot
  std::array<std::vector<double>, 2> position;   // [foot][n,3] m, world, a point of the foot
                                                 // (the CLI: its lowest contact point)
  std::vector<double> comVelocity;               // [n,3] m/s, world
  double forceThreshold = 0;                     // N
};

// One contact of one foot. A stance already under way at the first sample has no touchdown
// (NaN), one still under way at the last sample no liftoff (NaN).
struct Stance {
  int foot = kLeft;
  double touchdown = 0, liftoff = 0;             // s
  std::array<double, 2> touchdownPoint{};        // m, horizontal (x, y) of the foot at touchdown
};

struct Step {
  int foot = kLeft;          // the foot that lands at the start of the step
  double touchdown = 0;      // s, its touchdown
  double liftoff = 0;        // s, its liftoff (NaN if its stance outlasts the recording)
  double nextTouchdown = 0;  // s, the other foot's touchdown: the end of the step
  double stance = 0;         // s, liftoff − touchdown
  double flight = 0;         // s, nextTouchdown − liftoff; < 0 is double support
  double duration = 0;       // s, nextTouchdown − touchdown
  double frequency = 0;      // steps/s, 1 / duration
  double length = 0;         // m, along the direction of travel
  double strideLength = 0;   // m, this touchdown to the same foot's next one (NaN if none)
  double width = 0;          // m, step width: the sideways distance between the two touchdown
                             // points, across the direction of travel; > 0 with the left foot to
                             // the left of the right one, < 0 a crossover
  double speed = 0;          // m/s, mean COM velocity along the direction of travel
};

// Mean and sample standard deviation of the finite values (sd NaN with fewer than 2).
struct Statistic {
  int count = 0;
  double mean = 0, sd = 0;
};

struct Summary {
  double from = 0, to = 0;   // s, the window: steps that start and end inside it
  int steps = 0;
  int doubleSupportSteps = 0;    // steps with flight < 0
  int unpairedTouchdowns = 0;    // touchdowns followed by another of the same foot: no step
  Statistic stance, flight, duration, frequency, length, strideLength, width, speed;
  double comSpeed = 0;           // m/s, mean horizontal COM speed over the window's samples
};

struct GaitAnalysis {
  std::vector<Stance> stances;   // both feet, in order of touchdown (a stance without one first)
  std::vector<Step> steps;       // in time order
  std::vector<double> unpairedTouchdowns;  // s, touchdowns whose next touchdown is the same foot's
};

// Throws std::invalid_argument if the arrays' lengths disagree.
GaitAnalysis analyseGait(const GaitInput& input);

// Over the steps with from <= touchdown and nextTouchdown <= to (stance figures also need the
// liftoff inside). The COM speed is over the samples with from <= time <= to.
Summary summariseGait(const GaitAnalysis& analysis, const GaitInput& input, double from, double to);

Statistic statistic(const std::vector<double>& values);

// Published human running figures (assets/reference/human_running.yaml, docs/gait.md).
struct ReferenceValue {
  std::string quantity;      // "stance", "flight", "step_frequency", "step_length", "step_width"
  double value = 0;          // s, s, steps/s, m, m
  std::string source;        // key into ReferenceTable::sources
  std::string note;          // how it was obtained (read off a figure, derived, ...)
};
struct ReferenceRow {
  double speed = 0;          // m/s
  std::vector<ReferenceValue> values;
};
struct ReferenceTable {
  std::vector<std::pair<std::string, std::string>> sources;  // key, full citation
  std::vector<ReferenceRow> rows;                             // by increasing speed
};
// Throws InputError (file and line) for a missing file, an unknown key, a value without a
// source or a source without a citation.
ReferenceTable readReferenceTable(const std::string& path);

}  // namespace athletics::gait
