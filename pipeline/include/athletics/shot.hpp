// The shot: what an animator writes in shots/NAME.yaml, parsed and validated.
// Schema documented in shots/README.md. World frame: Z up, ground plane z = 0, SI units,
// angles in the YAML are degrees (animator-facing) and radians here (code-facing).
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace athletics {

using Vec3 = std::array<double, 3>;

// A rigid prop placed in the environment (track, springboard, horse, ...).
struct Prop {
  std::string name;
  std::string asset;            // path relative to the project root, inside assets/
  Vec3 position{0, 0, 0};       // metres, world frame
  double headingRad = 0;        // rotation about world Z
  Vec3 scale{1, 1, 1};
};

struct Environment {
  // Compliant ground (Hunt–Crossley, see sim/README.md).
  double groundStiffness = 1e6;      // Pa         plane-strain modulus of the Hertz contact
  double groundDissipation = 1.0;    // s/m        Hunt–Crossley dissipation
  double staticFriction = 0.9;       // unitless
  double dynamicFriction = 0.8;      // unitless
  double viscousFriction = 0.0;      // s/m
  std::vector<Prop> props;
};

// One key of an actor's choreography. At `time` the behaviour's parameters move to the
// values given, over `ramp` seconds (smoothly, never stepped). Which parameters exist depends
// on the behaviour (stand: pose; run: speed, heading, stop).
struct ChoreographyKey {
  double time = 0;                               // s from the start of the shot
  double ramp = 0.5;                             // s
  // run: "speed" (m/s, kRunMinSpeed–kRunMaxSpeed), "heading" (rad, never with a path),
  // "stop" (1: from `time` on, slow down and stop into a balanced stand; a stop key sets
  // nothing else, and no key follows it).
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> names;      // e.g. pose: "bow"
};

// The runner's limits an animator's request is checked against (issue 4, the paper's range).
constexpr double kRunMinSpeed = 2.5;             // m/s, slowest steady run
constexpr double kRunMaxSpeed = 5.0;             // m/s, fastest steady run
constexpr double kRunDefaultSpeed = 3.0;         // m/s, desired speed until a key sets one (start.speed 0)
// The sideways (centripetal) acceleration v^2/R a runner needs on a path corner of radius R at
// speed v, and the most of it `athletics check` allows: a corner is checked against the fastest
// speed the run requests, R >= v^2 / 0.5 (4 m/s: 32 m, 4.5 m/s: 40.5 m, 3 m/s: 18 m, 2.5 m/s:
// 12.5 m). The run controller's measured capability, not a physical limit (docs/running.md,
// round 19): 90° corners from a running start on [[0,0],[L,0],[L,2L]] run 3 s beyond the corner
// (tools/tune_run/suite.py --corner-acceleration A), eight start speeds nudged by up to
// ±0.15 m/s. At 0.5 m/s^2 they held 8/8 at 3 and 4 m/s, 6/8 at 4.5 m/s and 4/4 at 2.5 m/s (its
// nudges mirror upwards); at 0.75 m/s^2 8/8 at 4 m/s and 4/8 at 3 m/s; at 1 m/s^2 (the limit of
// rounds 6-18) 3 of the 12 trials check allowed. (Round 6 had measured 1.0 on single trials of
// an older gait.) Change it with new measurements.
constexpr double kRunMaxLateralAcceleration = 0.5;  // m/s^2
// The fastest speed a run on a path may ask for (start.speed and every speed key). The runner
// follows a path up to 4.5 m/s (a straight path from a running start, 20 s: 4/4 at 4.45-4.5 m/s,
// within 0.67 m), but not at 5 m/s: 1 of 4 at 4.95-5 m/s held, 2.3-6.4 m off the line, and
// 90° corners at 5 m/s fell at 0.5 m/s^2 too (0 of 4; docs/running.md, round 19).
constexpr double kRunMaxPathSpeed = 4.5;  // m/s
// Changes of speed `athletics check` allows (speed keys), the run controller's measured
// capability (docs/running.md, round 7; 2 s ramps, ensembles of 5 runs from start speeds nudged
// by up to 0.02 m/s): 3 -> 4 -> 3 m/s held 5/5 (16 s), 4 -> 3 5/5, 2.5 -> 3.5 5/5, 4 -> 4.5 5/5,
// 3.5 -> 4.5 4/5; 3 -> 4.5 -> 3 held 1/5 and every change to or from 5 m/s 0/5 (3 -> 5, 4 -> 5,
// 4.5 -> 5, 5 -> 4, and 4 -> 5 over 6 s). 5 m/s itself holds as a steady run from start.speed.
// Round 21 (pinned changes above 4.5 m/s): 3 -> 5 -> 3 reaches 5 m/s at 8 of 8 nudged starts,
// but half of them fall in the slow-down. Round 22 (a pinned slow-down brakes): from a running
// start at 5 m/s (8 nudges, 16-22 s) 5 -> 4 holds 8 of 8 and ends within 3 % (3.84-4.02 m/s),
// 4.75 -> 3.75 8 of 8 (3.54-3.68), 5 -> 3 8 of 8 (2.79-2.99); but 5 -> 4.5 ends 12 % low at 2 of 8
// (the pin ends at 4 m/s, run.yaml pinned_until). 4 -> 5 holds 8 of 8 with its key 4 s into a
// running start (5-6 of 8 in its first 2 s; steady 5 m/s from a running start holds 6 of 8 for
// 20 s), 3.75 -> 4.75 8 of 8, but 4.5 -> 5 5 of 8. So a change to or from faster than 4.5 m/s
// (up to 5) has its other end at kRunFastChangeOtherEnd or below; nothing else goes above 4.5.
constexpr double kRunMaxSpeedChange = 1.0;    // m/s per speed key
constexpr double kRunMaxChangingSpeed = 4.5;  // m/s, the fastest speed a change may start or end at, but:
constexpr double kRunFastChangeOtherEnd = 4.0;  // m/s: a change to or from faster than 4.5 m/s starts or ends at or below this
// How far start.position may be from a path's first point: the runner's pelvis starts up to
// this far off the path and steers onto it.
constexpr double kRunPathStartTolerance = 0.5;   // m

// A waypoint of a run path: a ground point and the radius of the arc rounding the corner there.
struct PathWaypoint {
  double x = 0, y = 0;        // m, ground plane (world X, Y)
  double cornerRadius = 0;    // m; 0 at the two ends and where the path goes straight on
};

// The ground path a runner follows (actors[i].path): straight segments between the waypoints,
// each corner rounded by a tangent-continuous circular arc (geometry: athletics/path.hpp).
// The loader has checked that every arc fits and that the runner can hold its radius.
struct RunPath {
  std::vector<PathWaypoint> waypoints;  // at least 2; radius resolved (the point's own, else cornerRadius)
  double cornerRadius = 0;              // m, the path's default radius as written (0 if not given)
  bool stopAtEnd = true;                // stop into a stand at the last waypoint; else run on straight
};

struct Actor {
  std::string name;
  std::string model;             // "man" or "woman": assets/models/MODEL/model.yaml
  std::string behaviour;         // "stand" or "run"
  std::string configuration;     // "" (the whole model) or a name in assets/models/configurations.yaml
  Vec3 startPosition{0, 0, 0};   // metres; the pelvis's ground projection at t = 0 (z ignored)
  double startHeadingRad = 0;    // facing direction about world Z, 0 = +X (with a path: its first segment's)
  double startSpeed = 0;         // m/s along the heading at t = 0 (run: 0 = from a stand, else already running)
  bool allowFall = false;        // if false a fall stops the sim stage with an error
  bool beyondLimits = false;     // run: corners and changes of speed beyond what the runner holds are
                                 // loaded (to measure the controller there), not rejected
  std::vector<ChoreographyKey> choreography;  // sorted by time
  std::optional<RunPath> path;   // run only: the path that sets the heading
};

// A scripted push: the only external force besides gravity and contact.
struct Disturbance {
  std::string actor;
  std::string body;              // segment name in the actor's model
  double start = 0;              // s
  double duration = 0;           // s
  Vec3 force{0, 0, 0};           // N, world frame, applied at the body's centre of mass
};

struct Camera {
  std::string type = "look_at";  // look_at | tracking | dolly
  Vec3 position{5, -5, 1.5};     // metres (look_at)
  Vec3 target{0, 0, 1};          // metres (look_at)
  std::string actor;             // tracking: whose centre of mass to follow
  Vec3 offset{4, -4, 0.5};       // tracking: camera position relative to the target
  double smoothing = 0.5;        // tracking: s, time constant of the follow filter
  std::vector<Vec3> path;        // dolly: control points
  double fovDeg = 40;            // vertical field of view
  double aperture = 0;           // m, 0 = pinhole
  double focusDistance = 0;      // m, 0 = at the target
};

struct Light {
  std::string type = "sun";      // sun | sky | area | point
  Vec3 direction{-0.5, 0.3, -1}; // sun: direction light travels
  Vec3 position{0, 0, 3};        // point, area
  Vec3 color{1, 1, 1};
  double intensity = 1;          // sun: W/m^2 scale; point: W; sky: radiance scale
  double angleDeg = 0.5;         // sun: angular diameter
  double size = 1;               // area: edge length, m
};

struct RenderSettings {
  int width = 1280, height = 720;
  int samplesPerPixel = 16;
  int maxBounces = 1;
  double shutter = 0.5;          // fraction of a frame the shutter is open
};

struct SimSettings {
  double sampleRate = 240;       // Hz, cache sampling, independent of fps
  double accuracy = 1e-3;        // integrator accuracy
  // CPodes' Newton convergence coefficient. 0.01 is what Simbody's CPodesIntegrator fixes (the
  // stage integrator's test compares the two to the bit with it). CPodes' own 0.1 takes ~25 % less
  // time but moves every trajectory, and it lost three running acceptance trials (BENCHMARKS.md,
  // sessions 21 and 24).
  double newtonConvergence = 0.01;
};

struct Shot {
  std::string file;              // path of the YAML it was read from
  std::string name;
  int firstFrame = 1, lastFrame = 1;
  double fps = 24;
  Environment environment;
  std::vector<Actor> actors;
  std::vector<Disturbance> disturbances;
  SimSettings sim;
  Camera camera;
  std::vector<Light> lights;
  RenderSettings render;

  // Simulated duration: from t = 0 to the end of the last frame.
  double duration() const { return (lastFrame - firstFrame + 1) / fps; }
};

// Reads and validates a shot. Throws InputError (errors.hpp) with FILE:LINE:COL for any
// problem; never returns a half-valid Shot. `projectRoot` bounds asset paths.
Shot loadShot(const std::string& path, const std::string& projectRoot);

// Canonical text of exactly the fields the simulation stage reads (name, frames, fps,
// environment, actors, disturbances, sim settings): the input of the sim stage's hash.
// Comments, key order and the camera/lights/render blocks do not change it.
std::string simInputsCanonical(const Shot& shot);

}  // namespace athletics
