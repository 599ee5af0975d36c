// The sim cache in HDF5 (C API). The layout is documented in docs/sim-cache.md.
//
// One table, listSimChannels(), names every numeric dataset with its units and columns; the
// writer, the reader and `athletics inspect` all walk it, so the three cannot disagree.
// Strings are fixed-length UTF-8 (null-terminated) so every byte lives inside a checksummed
// chunk or an attribute, and no global heap makes the file depend on allocation history.
#include "athletics/sim_cache.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "athletics/errors.hpp"
#include "hdf5_handle.hpp"
#include "plot_png.hpp"  // writeFileAtomically

namespace athletics {
namespace {

const char* const kUnitsSummary = "SI: m, kg, s, rad, N, N*m; world frame Z up";
const std::vector<std::string> kXyz{"x", "y", "z"};
const std::vector<std::string> kWxyz{"w", "x", "y", "z"};
const std::vector<std::string> kScalar{""};
constexpr hsize_t kChunkBytes = 64 * 1024;

// An HDF5 call failed; the public functions turn it into RunError or InputError.
struct Hdf5Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The innermost message HDF5 left on its error stack, e.g. "Fletcher32 checksum failed".
std::string hdf5Detail() {
  std::string detail;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* error, void* out) -> herr_t {
        auto& text = *static_cast<std::string*>(out);
        if (error->desc && *error->desc) text = error->desc;
        return 0;
      },
      &detail);
  H5Eclear2(H5E_DEFAULT);
  return detail;
}

[[noreturn]] void fail(const std::string& what) {
  const std::string detail = hdf5Detail();
  throw Hdf5Failure(detail.empty() ? what : what + " (" + detail + ")");
}

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

using Handle = Hdf5Handle<fail>;  // hdf5_handle.hpp

// --- the channel table ---------------------------------------------------------------------

void addChannel(std::vector<SimChannel>& out, std::string path, const char* units,
                const std::vector<std::string>& components, const std::vector<double>& values) {
  SimChannel channel;
  channel.path = std::move(path);
  channel.units = units;
  channel.components = components;
  channel.doubles = &values;
  out.push_back(std::move(channel));
}

void addActorChannels(std::vector<SimChannel>& out, const ActorTrack& actor) {
  const std::string base = "actors/" + actor.name + "/";
  addChannel(out, base + "com", "m", kXyz, actor.com);
  addChannel(out, base + "com_velocity", "m/s", kXyz, actor.comVelocity);
  addChannel(out, base + "com_acceleration", "m/s^2", kXyz, actor.comAcceleration);
  addChannel(out, base + "angular_momentum", "kg*m^2/s", kXyz, actor.angularMomentum);
  addChannel(out, base + "contact_force", "N", kXyz, actor.contactForce);
  addChannel(out, base + "disturbance_force", "N", kXyz, actor.disturbanceForce);
  SimChannel state;
  state.path = base + "state";
  state.units = "1";
  state.components = kScalar;
  state.scalar = true;
  state.ints = &actor.state;
  out.push_back(std::move(state));
  for (const BodyTrack& body : actor.bodies) {
    const std::string group = base + "bodies/" + body.name + "/";
    addChannel(out, group + "position", "m", kXyz, body.position);
    addChannel(out, group + "orientation", "1", kWxyz, body.orientation);
  }
  for (const JointTrack& joint : actor.joints) {
    const std::string group = base + "joints/" + joint.name + "/";
    addChannel(out, group + "angle", "rad", joint.dofNames, joint.angle);
    addChannel(out, group + "desired", "rad", joint.dofNames, joint.desired);
    addChannel(out, group + "torque", "N*m", joint.dofNames, joint.torque);
  }
  for (const ContactTrack& contact : actor.contacts) {
    const std::string group = base + "contacts/" + contact.name + "/";
    addChannel(out, group + "position", "m", kXyz, contact.position);
    addChannel(out, group + "force", "N", kXyz, contact.force);
  }
  for (const SignalTrack& signal : actor.signals) {
    addChannel(out, base + "controller/" + signal.name, signal.units.c_str(), kScalar, signal.values);
    out.back().scalar = true;
    out.back().description = signal.description;
  }
}

// --- writing -------------------------------------------------------------------------------

// Creation property lists that keep the file free of timestamps and remember creation order.
Handle groupCreationPlist() {
  Handle plist(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "creating a group property list");
  check(H5Pset_obj_track_times(plist, 0), "disabling group timestamps");
  check(H5Pset_link_creation_order(plist, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "tracking link creation order");
  return plist;
}

Handle stringType(size_t length) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "creating a string type");
  check(H5Tset_size(type, length + 1), "sizing a string type");
  check(H5Tset_strpad(type, H5T_STR_NULLTERM), "setting string padding");
  check(H5Tset_cset(type, H5T_CSET_UTF8), "setting string encoding");
  return type;
}

void writeAttribute(hid_t object, const char* name, hid_t type, hid_t space, const void* data) {
  Handle attribute(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                   std::string("creating attribute ") + name);
  check(H5Awrite(attribute, type, data), std::string("writing attribute ") + name);
}

void writeStringsAttribute(hid_t object, const char* name, const std::vector<std::string>& values) {
  size_t length = 0;
  for (const std::string& value : values) length = std::max(length, value.size());
  std::vector<char> buffer(values.size() * (length + 1), '\0');
  for (size_t i = 0; i < values.size(); ++i)
    std::memcpy(&buffer[i * (length + 1)], values[i].data(), values[i].size());
  const hsize_t count = values.size();
  Handle type = stringType(length);
  Handle space(H5Screate_simple(1, &count, nullptr), H5Sclose, "creating a dataspace");
  writeAttribute(object, name, type, space, buffer.data());
}

void writeStringAttribute(hid_t object, const char* name, const std::string& value) {
  Handle type = stringType(value.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "creating a dataspace");
  std::vector<char> buffer(value.begin(), value.end());
  buffer.push_back('\0');
  writeAttribute(object, name, type, space, buffer.data());
}

void writeDoublesAttribute(hid_t object, const char* name, const double* values, hsize_t count) {
  Handle space(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr),
               H5Sclose, "creating a dataspace");
  writeAttribute(object, name, H5T_IEEE_F64LE, space, values);
}

void writeIntAttribute(hid_t object, const char* name, int value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "creating a dataspace");
  const int32_t stored = value;
  writeAttribute(object, name, H5T_STD_I32LE, space, &stored);
}

// Writes an [rows] or [rows, columns] dataset: chunked, deflate 4, then Fletcher-32 over the
// stored (compressed) bytes. The first dimension is unlimited so that rows = 0 is legal.
void writeDataset(hid_t parent, const std::string& name, hid_t fileType, hid_t memoryType,
                  hsize_t rows, hsize_t columns, bool scalar, hsize_t elementBytes,
                  const void* data, const char* units) {
  const int rank = scalar ? 1 : 2;
  const hsize_t dims[2] = {rows, columns};
  const hsize_t maxDims[2] = {H5S_UNLIMITED, columns};
  const hsize_t rowBytes = std::max<hsize_t>(1, columns * elementBytes);
  const hsize_t chunk[2] = {std::clamp<hsize_t>(kChunkBytes / rowBytes, 1, std::max<hsize_t>(rows, 1)),
                            std::max<hsize_t>(columns, 1)};
  Handle space(H5Screate_simple(rank, dims, maxDims), H5Sclose, "creating dataspace for " + name);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "creating a dataset property list");
  check(H5Pset_obj_track_times(plist, 0), "disabling dataset timestamps");
  check(H5Pset_chunk(plist, rank, chunk), "chunking " + name);
  check(H5Pset_deflate(plist, 4), "enabling deflate for " + name);
  check(H5Pset_fletcher32(plist), "enabling Fletcher-32 for " + name);
  Handle dataset(H5Dcreate2(parent, name.c_str(), fileType, space, H5P_DEFAULT, plist, H5P_DEFAULT),
                 H5Dclose, "creating dataset " + name);
  if (rows > 0) check(H5Dwrite(dataset, memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "writing " + name);
  writeStringAttribute(dataset, "units", units);
}

// The events table: a compound dataset {time f8, from str, to str}, one row per transition.
void writeEvents(hid_t actorGroup, const std::vector<StateEvent>& events) {
  size_t fromLength = 0, toLength = 0;
  for (const StateEvent& event : events) {
    fromLength = std::max(fromLength, event.from.size());
    toLength = std::max(toLength, event.to.size());
  }
  Handle fromType = stringType(fromLength), toType = stringType(toLength);
  const size_t rowBytes = sizeof(double) + fromLength + 1 + toLength + 1;
  Handle rowType(H5Tcreate(H5T_COMPOUND, rowBytes), H5Tclose, "creating the events type");
  check(H5Tinsert(rowType, "time", 0, H5T_IEEE_F64LE), "building the events type");
  check(H5Tinsert(rowType, "from", sizeof(double), fromType), "building the events type");
  check(H5Tinsert(rowType, "to", sizeof(double) + fromLength + 1, toType), "building the events type");
  std::vector<char> buffer(events.size() * rowBytes, '\0');
  for (size_t i = 0; i < events.size(); ++i) {
    char* row = &buffer[i * rowBytes];
    double time = events[i].time;
    std::memcpy(row, &time, sizeof time);  // H5T_IEEE_F64LE: this is a little-endian machine
    std::memcpy(row + sizeof(double), events[i].from.data(), events[i].from.size());
    std::memcpy(row + sizeof(double) + fromLength + 1, events[i].to.data(), events[i].to.size());
  }
  writeDataset(actorGroup, "events", rowType, rowType, events.size(), 1, true, rowBytes,
               buffer.data(), "s");
}

// Creates groups on demand, in the order the channel table first names them, and lets a hook
// add the attributes that belong to a group (actor mass, joint dof names, contact body).
class GroupMaker {
 public:
  using Hook = std::function<void(hid_t)>;
  GroupMaker(hid_t file, std::map<std::string, Hook> hooks) : file_(file), hooks_(std::move(hooks)) {}

  // Returns the group holding dataset `path`, creating it and its parents if needed.
  hid_t parentOf(const std::string& path) {
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? file_ : group(path.substr(0, slash));
  }

  hid_t group(const std::string& path) {
    auto found = groups_.find(path);
    if (found != groups_.end()) return *found->second;
    hid_t parent = parentOf(path);
    const std::string name = path.substr(path.rfind('/') + 1);
    Handle plist = groupCreationPlist();
    auto created = std::make_unique<Handle>(
        H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, plist, H5P_DEFAULT), H5Gclose,
        "creating group " + path);
    auto hook = hooks_.find(path);
    if (hook != hooks_.end()) hook->second(*created);
    return *groups_.emplace(path, std::move(created)).first->second;
  }

 private:
  hid_t file_;
  std::map<std::string, Hook> hooks_;
  std::map<std::string, std::unique_ptr<Handle>> groups_;
};

std::map<std::string, GroupMaker::Hook> groupAttributeHooks(const SimRecording& recording) {
  std::map<std::string, GroupMaker::Hook> hooks;
  for (const ActorTrack& actor : recording.actors) {
    const std::string base = "actors/" + actor.name;
    hooks[base] = [&actor](hid_t group) {
      writeDoublesAttribute(group, "mass", &actor.mass, 1);
      writeStringAttribute(group, "model", actor.model);
      writeStringAttribute(group, "behaviour", actor.behaviour);
    };
    for (const JointTrack& joint : actor.joints)
      hooks[base + "/joints/" + joint.name] = [&joint](hid_t group) {
        writeIntAttribute(group, "dof", joint.dof);
        writeStringsAttribute(group, "dof_names", joint.dofNames);
      };
    for (const ContactTrack& contact : actor.contacts)
      hooks[base + "/contacts/" + contact.name] = [&contact](hid_t group) {
        writeStringAttribute(group, "body", contact.body);
      };
  }
  return hooks;
}

void writeRootAttributes(hid_t file, const SimRecording& recording) {
  writeIntAttribute(file, "format_version", recording.formatVersion);
  writeStringAttribute(file, "tool_version", recording.toolVersion);
  writeStringAttribute(file, "shot", recording.shotName);
  writeStringAttribute(file, "input_hash", recording.inputHash);
  writeStringAttribute(file, "units", kUnitsSummary);
  writeDoublesAttribute(file, "sample_rate", &recording.sampleRate, 1);
  writeDoublesAttribute(file, "gravity", recording.gravity.data(), 3);
}

const ActorTrack* actorNamed(const SimRecording& recording, const std::string& name) {
  for (const ActorTrack& actor : recording.actors)
    if (actor.name == name) return &actor;
  return nullptr;
}

void writeChannel(GroupMaker& groups, const SimChannel& channel, const SimRecording& recording) {
  const size_t rows = recording.time.size();
  const size_t columns = channel.components.size();
  const size_t size = channel.doubles ? channel.doubles->size() : channel.ints->size();
  if (size != rows * columns)
    throw Hdf5Failure(channel.path + " has " + std::to_string(size) + " values, expected " +
                      std::to_string(rows) + " samples x " + std::to_string(columns));
  hid_t parent = groups.parentOf(channel.path);
  const std::string name = channel.path.substr(channel.path.rfind('/') + 1);
  if (channel.doubles) {
    writeDataset(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, rows, columns, channel.scalar,
                 sizeof(double), channel.doubles->data(), channel.units.c_str());
    if (!channel.description.empty()) {
      Handle dataset(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "reopening " + channel.path);
      writeStringAttribute(dataset, "description", channel.description);
    }
    return;
  }
  writeDataset(parent, name, H5T_STD_I32LE, H5T_NATIVE_INT32, rows, columns, true, sizeof(int32_t),
               channel.ints->data(), channel.units.c_str());
  // The state's names and the transitions between them sit beside the state indices.
  const std::string actorName = channel.path.substr(7, channel.path.size() - 7 - 6);
  const ActorTrack& actor = *actorNamed(recording, actorName);
  Handle dataset(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "reopening " + channel.path);
  writeStringsAttribute(dataset, "state_names", actor.stateNames);
  writeEvents(parent, actor.events);
}

void writeFile(const std::string& path, const SimRecording& recording) {
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "creating a file property list");
  check(H5Pset_obj_track_times(fcpl, 0), "disabling root group timestamps");
  check(H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
        "tracking link creation order");
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT), H5Fclose,
              "creating " + path);
  writeRootAttributes(file, recording);
  GroupMaker groups(file, groupAttributeHooks(recording));
  groups.group("actors");  // present even when the shot has no actors
  for (const SimChannel& channel : listSimChannels(recording)) writeChannel(groups, channel, recording);
  check(H5Fflush(file, H5F_SCOPE_LOCAL), "flushing " + path);
}

// --- reading -------------------------------------------------------------------------------

bool hasAttribute(hid_t object, const char* name) { return H5Aexists(object, name) > 0; }

Handle openAttribute(hid_t object, const char* name) {
  if (!hasAttribute(object, name)) throw Hdf5Failure(std::string("missing attribute '") + name + "'");
  return Handle(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, std::string("opening attribute ") + name);
}

std::vector<std::string> readStringsAttribute(hid_t object, const char* name) {
  Handle attribute = openAttribute(object, name);
  Handle type(H5Aget_type(attribute), H5Tclose, std::string("reading the type of ") + name);
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) > 0)
    throw Hdf5Failure(std::string("attribute '") + name + "' is not a fixed-length string");
  Handle space(H5Aget_space(attribute), H5Sclose, std::string("reading the shape of ") + name);
  const size_t count = size_t(H5Sget_simple_extent_npoints(space));
  const size_t length = H5Tget_size(type);
  std::vector<char> buffer(count * length + 1, '\0');
  check(H5Aread(attribute, type, buffer.data()), std::string("reading attribute ") + name);
  std::vector<std::string> values;
  for (size_t i = 0; i < count; ++i) {
    const char* start = &buffer[i * length];
    values.emplace_back(start, strnlen(start, length));
  }
  return values;
}

std::string readStringAttribute(hid_t object, const char* name) {
  std::vector<std::string> values = readStringsAttribute(object, name);
  if (values.size() != 1) throw Hdf5Failure(std::string("attribute '") + name + "' is not one string");
  return values[0];
}

std::vector<double> readDoublesAttribute(hid_t object, const char* name) {
  Handle attribute = openAttribute(object, name);
  Handle space(H5Aget_space(attribute), H5Sclose, std::string("reading the shape of ") + name);
  std::vector<double> values(size_t(H5Sget_simple_extent_npoints(space)));
  check(H5Aread(attribute, H5T_NATIVE_DOUBLE, values.data()), std::string("reading attribute ") + name);
  return values;
}

double readDoubleAttribute(hid_t object, const char* name) {
  std::vector<double> values = readDoublesAttribute(object, name);
  if (values.size() != 1) throw Hdf5Failure(std::string("attribute '") + name + "' is not one number");
  return values[0];
}

int readIntAttribute(hid_t object, const char* name) {
  Handle attribute = openAttribute(object, name);
  int32_t value = 0;
  check(H5Aread(attribute, H5T_NATIVE_INT32, &value), std::string("reading attribute ") + name);
  return value;
}

Handle openGroup(hid_t parent, const std::string& path) {
  if (H5Lexists(parent, path.c_str(), H5P_DEFAULT) <= 0) throw Hdf5Failure("missing group '" + path + "'");
  return Handle(H5Gopen2(parent, path.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + path);
}

Handle openDataset(hid_t file, const std::string& path) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) {
    // H5Lexists fails rather than answering when a parent group is missing.
    H5Eclear2(H5E_DEFAULT);
    throw Hdf5Failure("missing dataset '" + path + "'");
  }
  return Handle(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + path);
}

// The names of a group's members, in creation order.
std::vector<std::string> memberNames(hid_t parent, const std::string& path) {
  Handle group = openGroup(parent, path);
  std::vector<std::string> names;
  check(H5Literate(group, H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr,
                   [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
                     static_cast<std::vector<std::string>*>(out)->push_back(name);
                     return 0;
                   },
                   &names),
        "listing " + path);
  return names;
}

void checkShape(hid_t dataset, const std::string& path, hsize_t rows, hsize_t columns, bool scalar) {
  Handle space(H5Dget_space(dataset), H5Sclose, "reading the shape of " + path);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  const bool ok = scalar ? rank == 1 && dims[0] == rows : rank == 2 && dims[0] == rows && dims[1] == columns;
  if (!ok)
    throw Hdf5Failure("dataset '" + path + "' has the wrong shape: expected [" + std::to_string(rows) +
                      (scalar ? "" : "," + std::to_string(columns)) + "]");
}

void readValues(hid_t dataset, const std::string& path, hid_t memoryType, void* data, size_t count) {
  if (count == 0) return;
  check(H5Dread(dataset, memoryType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        "dataset '" + path + "' failed to read or failed its checksum");
}

std::vector<StateEvent> readEvents(hid_t file, const std::string& path) {
  Handle dataset = openDataset(file, path);
  Handle fileType(H5Dget_type(dataset), H5Tclose, "reading the type of " + path);
  const int fromIndex = H5Tget_member_index(fileType, "from"), toIndex = H5Tget_member_index(fileType, "to");
  if (H5Tget_class(fileType) != H5T_COMPOUND || fromIndex < 0 || toIndex < 0 ||
      H5Tget_member_index(fileType, "time") < 0)
    throw Hdf5Failure("dataset '" + path + "' is not a {time, from, to} table");
  Handle fromFileType(H5Tget_member_type(fileType, unsigned(fromIndex)), H5Tclose, "reading " + path);
  Handle toFileType(H5Tget_member_type(fileType, unsigned(toIndex)), H5Tclose, "reading " + path);
  const size_t fromLength = H5Tget_size(fromFileType), toLength = H5Tget_size(toFileType);
  Handle fromType = stringType(fromLength - 1), toType = stringType(toLength - 1);
  const size_t rowBytes = sizeof(double) + fromLength + toLength;
  Handle rowType(H5Tcreate(H5T_COMPOUND, rowBytes), H5Tclose, "creating the events type");
  check(H5Tinsert(rowType, "time", 0, H5T_NATIVE_DOUBLE), "building the events type");
  check(H5Tinsert(rowType, "from", sizeof(double), fromType), "building the events type");
  check(H5Tinsert(rowType, "to", sizeof(double) + fromLength, toType), "building the events type");
  Handle space(H5Dget_space(dataset), H5Sclose, "reading the shape of " + path);
  const size_t count = size_t(H5Sget_simple_extent_npoints(space));
  std::vector<char> buffer(count * rowBytes);
  readValues(dataset, path, rowType, buffer.data(), count);
  std::vector<StateEvent> events(count);
  for (size_t i = 0; i < count; ++i) {
    const char* row = &buffer[i * rowBytes];
    std::memcpy(&events[i].time, row, sizeof(double));
    events[i].from.assign(row + sizeof(double), strnlen(row + sizeof(double), fromLength));
    events[i].to.assign(row + sizeof(double) + fromLength,
                        strnlen(row + sizeof(double) + fromLength, toLength));
  }
  return events;
}

// A name such as "foot_l/heel" is stored as nested groups; `isLeaf` tells the group that holds
// one track's datasets from a group that only holds deeper names.
using LeafTest = std::function<bool(hid_t group)>;

LeafTest hasLink(const char* name) {
  return [name](hid_t group) { return H5Lexists(group, name, H5P_DEFAULT) > 0; };
}

LeafTest hasAttributeNamed(const char* name) {
  return [name](hid_t group) { return hasAttribute(group, name); };
}

void collectLeafGroups(hid_t parent, const std::string& path, const std::string& prefix,
                       const LeafTest& isLeaf, std::vector<std::string>& out) {
  for (const std::string& name : memberNames(parent, path)) {
    const std::string child = path + "/" + name;
    Handle group = openGroup(parent, child);
    if (isLeaf(group))
      out.push_back(prefix + name);
    else
      collectLeafGroups(parent, child, prefix + name + "/", isLeaf, out);
  }
}

// The track names under `path` (bodies, joints, contacts); none if the group is absent.
std::vector<std::string> leafGroups(hid_t file, const std::string& path, const LeafTest& isLeaf) {
  std::vector<std::string> names;
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) > 0) collectLeafGroups(file, path, "", isLeaf, names);
  return names;
}

// Everything but the channel data: names, attributes, events.
ActorTrack readActorSkeleton(hid_t file, const std::string& name) {
  const std::string base = "actors/" + name;
  ActorTrack actor;
  actor.name = name;
  {
    Handle group = openGroup(file, base);
    actor.mass = readDoubleAttribute(group, "mass");
    actor.model = readStringAttribute(group, "model");
    actor.behaviour = readStringAttribute(group, "behaviour");
  }
  {
    Handle state = openDataset(file, base + "/state");
    actor.stateNames = readStringsAttribute(state, "state_names");
  }
  actor.events = readEvents(file, base + "/events");
  for (const std::string& body : leafGroups(file, base + "/bodies", hasLink("position")))
    actor.bodies.push_back({body, {}, {}});
  for (const std::string& jointName : leafGroups(file, base + "/joints", hasAttributeNamed("dof_names"))) {
    Handle group = openGroup(file, base + "/joints/" + jointName);
    JointTrack joint;
    joint.name = jointName;
    joint.dofNames = readStringsAttribute(group, "dof_names");
    joint.dof = int(joint.dofNames.size());
    actor.joints.push_back(std::move(joint));
  }
  for (const std::string& contactName : leafGroups(file, base + "/contacts", hasAttributeNamed("body"))) {
    Handle group = openGroup(file, base + "/contacts/" + contactName);
    actor.contacts.push_back({contactName, readStringAttribute(group, "body"), {}, {}});
  }
  if (H5Lexists(file, (base + "/controller").c_str(), H5P_DEFAULT) > 0)
    for (const std::string& signalName : memberNames(file, base + "/controller")) {
      Handle dataset = openDataset(file, base + "/controller/" + signalName);
      const std::string description = hasAttribute(dataset, "description") ? readStringAttribute(dataset, "description") : "";
      actor.signals.push_back({signalName, readStringAttribute(dataset, "units"), description, {}});
    }
  return actor;
}

Handle openCacheFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw Hdf5Failure("no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Hdf5Failure("not an HDF5 file: re-run the sim stage");
  return Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening the file");
}

void readHeader(hid_t file, SimCacheHeader& header) {
  header.formatVersion = readIntAttribute(file, "format_version");
  header.toolVersion = readStringAttribute(file, "tool_version");
  header.shotName = readStringAttribute(file, "shot");
  header.inputHash = readStringAttribute(file, "input_hash");
}

SimRecording readFile(const std::string& path) {
  Handle file = openCacheFile(path);
  SimCacheHeader header;
  readHeader(file, header);
  if (header.formatVersion != kSimCacheFormatVersion)
    throw Hdf5Failure("was written by format version " + std::to_string(header.formatVersion) +
                      "; this tool reads version " + std::to_string(kSimCacheFormatVersion) +
                      ": re-run the sim stage");
  SimRecording recording;
  recording.formatVersion = header.formatVersion;
  recording.toolVersion = header.toolVersion;
  recording.shotName = header.shotName;
  recording.inputHash = header.inputHash;
  recording.sampleRate = readDoubleAttribute(file, "sample_rate");
  const std::vector<double> gravity = readDoublesAttribute(file, "gravity");
  if (gravity.size() != 3) throw Hdf5Failure("attribute 'gravity' does not have 3 values");
  std::copy(gravity.begin(), gravity.end(), recording.gravity.begin());
  for (const std::string& name : memberNames(file, "actors"))
    recording.actors.push_back(readActorSkeleton(file, name));

  // The channel table points into `recording`; fill each vector it names. The first entry is
  // /time, which fixes the sample count for every later one.
  size_t rows = 0;
  for (const SimChannel& channel : listSimChannels(recording)) {
    Handle dataset = openDataset(file, channel.path);
    if (channel.path == "time") {
      Handle space(H5Dget_space(dataset), H5Sclose, "reading the shape of time");
      rows = size_t(H5Sget_simple_extent_npoints(space));
    }
    const size_t columns = channel.components.size();
    checkShape(dataset, channel.path, rows, columns, channel.scalar);
    if (channel.doubles) {
      auto& values = const_cast<std::vector<double>&>(*channel.doubles);
      values.resize(rows * columns);
      readValues(dataset, channel.path, H5T_NATIVE_DOUBLE, values.data(), values.size());
    } else {
      auto& values = const_cast<std::vector<int32_t>&>(*channel.ints);
      values.resize(rows);
      readValues(dataset, channel.path, H5T_NATIVE_INT32, values.data(), values.size());
    }
  }
  return recording;
}

// HDF5 prints its error stack to stderr by default; we report errors ourselves.
void silenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace

std::vector<SimChannel> listSimChannels(const SimRecording& recording) {
  std::vector<SimChannel> channels;
  addChannel(channels, "time", "s", kScalar, recording.time);
  channels.back().scalar = true;
  for (const ActorTrack& actor : recording.actors) addActorChannels(channels, actor);
  return channels;
}

void writeSimCache(const std::string& path, const SimRecording& recording) {
  silenceHdf5();
  writeFileAtomically(path, [&](const std::string& temporary) { writeFile(temporary, recording); });
}

SimRecording readSimCache(const std::string& path) {
  silenceHdf5();
  try {
    return readFile(path);
  } catch (const Hdf5Failure& error) {
    throw InputError({path, 0, 0}, "", error.what());
  }
}

bool readSimCacheHeader(const std::string& path, SimCacheHeader& header) {
  silenceHdf5();
  try {
    Handle file = openCacheFile(path);
    readHeader(file, header);
    return true;
  } catch (const Hdf5Failure&) {
    return false;
  }
}

bool verifySimCache(const std::string& path) {
  try {
    readSimCache(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace athletics
