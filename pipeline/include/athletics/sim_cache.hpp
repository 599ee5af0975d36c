// The simulation stage's cache, cache/SHOT/sim.h5: what the sim stage records and every later
// stage (cloth, render, inspect) reads. Layout documented in docs/sim-cache.md.
// All arrays are row-major, sample-major: element (i, k) of an [n, K] channel is data[i*K + k].
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace athletics {

// Bumped whenever the layout changes; a cache with another version is rebuilt, never read.
// 2: actors/NAME/controller/, the behaviour controller's own signals (SignalTrack).
constexpr int kSimCacheFormatVersion = 2;

struct BodyTrack {
  std::string name;
  std::vector<double> position;     // [n,3] m, body frame origin in world (X_GB translation)
  std::vector<double> orientation;  // [n,4] quaternion w,x,y,z, world-from-body rotation
};

struct JointTrack {
  std::string name;
  int dof = 1;                      // 1, 2 or 3
  std::vector<std::string> dofNames;// [dof]
  std::vector<double> angle;        // [n,dof] rad
  std::vector<double> desired;      // [n,dof] rad, the PD servo's set point
  std::vector<double> torque;       // [n,dof] N·m, applied by the servo (after limits)
};

// A named contact sphere on a segment (heel, ball, toe, hand, knee, ...).
struct ContactTrack {
  std::string name;                 // e.g. "foot_l/heel"
  std::string body;
  std::vector<double> position;     // [n,3] m, the sphere's lowest point in world
  std::vector<double> force;        // [n,3] N, ground on body, world frame
};

// One of the behaviour controller's own signals, sampled with the motion: what it aimed for
// (the desired speed, heading, lean) and what it adapted as it went (the speed integral, the
// push-off's thrust scale), so that a cache shows why the athlete moved as it did, not only how.
struct SignalTrack {
  std::string name;                 // e.g. "desired_speed"
  std::string units;                // e.g. "m/s"; "1" for a ratio, an index or a flag
  std::string description;          // one line, stored as the dataset's `description` attribute
  std::vector<double> values;       // [n]
};

struct StateEvent {
  double time = 0;                  // s
  std::string from, to;             // controller state names
};

struct ActorTrack {
  std::string name;
  std::string model;
  std::string behaviour;
  double mass = 0;                          // kg, attribute
  std::vector<double> com;                  // [n,3] m
  std::vector<double> comVelocity;          // [n,3] m/s
  std::vector<double> angularMomentum;      // [n,3] kg·m²/s about the com, world axes
  std::vector<double> contactForce;         // [n,3] N, sum over all contacts
  std::vector<double> disturbanceForce;     // [n,3] N, sum of scripted pushes
  std::vector<double> comAcceleration;      // [n,3] m/s², from the multibody solution
  std::vector<std::string> stateNames;      // the controller's state names
  std::vector<int32_t> state;               // [n] index into stateNames
  std::vector<StateEvent> events;
  std::vector<BodyTrack> bodies;
  std::vector<JointTrack> joints;
  std::vector<ContactTrack> contacts;
  std::vector<SignalTrack> signals;         // the controller's, in its own order (none for some behaviours)
};

struct SimRecording {
  // Header attributes.
  int formatVersion = kSimCacheFormatVersion;
  std::string toolVersion;
  std::string shotName;
  std::string inputHash;                    // hex SHA-256 of the sim stage's inputs
  double sampleRate = 240;                  // Hz
  std::array<double, 3> gravity{0, 0, -9.80665};  // m/s²
  std::vector<double> time;                 // [n] s
  std::vector<ActorTrack> actors;
};

// Writes atomically: a temporary file beside `path`, then rename. Datasets are chunked with
// the Fletcher-32 checksum filter and deflate, so corruption is detected on read.
// Byte-for-byte deterministic for the same recording. Throws RunError on I/O failure.
void writeSimCache(const std::string& path, const SimRecording& recording);

// Reads the whole cache. Throws InputError if the file is not a sim cache, has another
// format version, or fails a checksum.
SimRecording readSimCache(const std::string& path);

// Reads only the header (version, hash) without the datasets; returns false if the file is
// missing or unreadable as a sim cache. Used to decide whether the stage must run again.
struct SimCacheHeader {
  int formatVersion = 0;
  std::string toolVersion, shotName, inputHash;
};
bool readSimCacheHeader(const std::string& path, SimCacheHeader& header);

// True if every dataset reads back and passes its checksum.
bool verifySimCache(const std::string& path);

// One numeric channel of a recording, in file order: what `athletics inspect --channels` lists
// and what --csv / --plot read. Points into the recording, which must outlive it.
struct SimChannel {
  std::string path;                     // dataset path without leading slash, "actors/anna/com"
  std::string units;                    // the dataset's `units` attribute
  std::string description;              // the dataset's `description` attribute (controller signals), else empty
  std::vector<std::string> components;  // column names: x,y,z / w,x,y,z / dof names; {""} if scalar
  bool scalar = false;                  // an [n] dataset (time, state) rather than [n, K]
  const std::vector<double>* doubles = nullptr;  // [n, components.size()], or
  const std::vector<int32_t>* ints = nullptr;    // [n] (the controller state)
  double at(size_t sample, size_t component) const {
    const size_t index = sample * components.size() + component;
    return doubles ? (*doubles)[index] : double((*ints)[index]);
  }
};
std::vector<SimChannel> listSimChannels(const SimRecording& recording);

}  // namespace athletics
