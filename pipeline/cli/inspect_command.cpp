// athletics inspect CACHE.h5: summarise, list, export or plot a sim cache. It only reads the
// cache through athletics/sim_cache.hpp and formats what it finds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "athletics/errors.hpp"
#include "athletics/sim_cache.hpp"
#include "commands.hpp"
#include "../src/gait.hpp"      // pipeline/src is private to the library
#include "../src/plot_png.hpp"

namespace athletics::cli {
namespace {

const char* kInspectUsage =
    "usage: athletics inspect CACHE.h5 [OPTION]\n"
    "\n"
    "With no option, prints a summary: shot, versions, input hash, duration, and per actor its\n"
    "model, behaviour, mass, bodies, joints, contacts, the states visited and the time in each.\n"
    "\n"
    "options:\n"
    "  --channels                 list every channel with its shape and units (and, for the\n"
    "                             controller's own signals, what each one is)\n"
    "  --events                   list the controller state transitions\n"
    "  --json                     the summary as JSON\n"
    "  --csv CHANNEL... [-o FILE] the channels' samples as CSV (stdout, or FILE written atomically)\n"
    "  --plot X Y -o FILE.png     plot Y against X; X and Y are `time`, a one-column channel or\n"
    "                             CHANNEL.COMPONENT (e.g. actors/anna/joints/hip_l/angle.hip_l_pitch);\n"
    "                             angles are shown in degrees\n"
    "  --gait [--json] [--compare [--root DIR]]\n"
    "                             per runner (actors with behaviour run, or --actor): every step's\n"
    "                             stance, flight (< 0: double support), step time and frequency,\n"
    "                             step and stride length and COM speed, then mean and sd; stance\n"
    "                             is where the vertical ground force on a foot's contact spheres\n"
    "                             exceeds 3% of body weight (docs/gait.md). --compare prints the\n"
    "                             means beside published human running data\n"
    "                             (assets/reference/human_running.yaml under DIR, default\n"
    "                             $ATHLETICS_ROOT, else the source tree)\n"
    "  --phase-plot -o FILE.png [--side left|right]\n"
    "                             knee flexion against hip flexion (deg) over the first complete\n"
    "                             stride of the SIDE foot (default left) after --from: touchdown\n"
    "                             to its next touchdown, with touchdown and liftoff marked\n"
    "                             (the paper's hip-knee phase plot)\n"
    "  --actor NAME               with --gait or --phase-plot: this actor only\n"
    "  --from T0 --to T1          with --csv or --plot, only the samples with T0 <= time <= T1;\n"
    "                             with --gait, the steps that start and end inside; with\n"
    "                             --phase-plot, the stride must start after T0 and end before T1\n"
    "  -h, --help                 this text\n"
    "\n"
    "Channel names are as --channels lists them; a leading slash is optional.\n";

enum class Mode { kSummary, kChannels, kEvents, kJson, kCsv, kPlot, kGait, kPhasePlot };

// A foot is in stance while the ground carries more than this fraction of the body weight on
// it: far above the contact model's noise on an unloaded sphere (< 1 N), far below the forces
// of a real stance (1-3 body weights), so the crossings sit on the steep flanks of the force.
constexpr double kStanceFractionOfWeight = 0.03;

struct Options {
  std::string file;
  Mode mode = Mode::kSummary;
  bool help = false;
  std::vector<std::string> channels;  // --csv
  std::string plotX, plotY;           // --plot
  std::string output;                 // -o
  std::optional<double> from, to;     // s
  bool json = false;                  // --json: the summary, or with --gait the gait report
  bool compare = false;               // --gait --compare
  std::string actor;                  // --actor
  std::string side;                   // --phase-plot --side
  std::string root;                   // --root, for --compare
};

[[noreturn]] void badArgument(const std::string& option, const std::string& message) {
  throw InputError({"athletics inspect", 0, 0}, option, message + " (see athletics inspect --help)");
}

double parseTime(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
    badArgument(option, "'" + text + "' is not a time in seconds");
  return value;
}

void setMode(Options& options, Mode mode, const std::string& option) {
  if (options.mode != Mode::kSummary)
    badArgument(option, "only one of --channels, --events, --json, --csv, --plot, --gait, --phase-plot");
  options.mode = mode;
}

Options parseOptions(const std::vector<std::string>& args) {
  Options options;
  auto value = [&](size_t& i) -> const std::string& {
    if (i + 1 >= args.size()) badArgument(args[i], "needs a value");
    return args[++i];
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      options.help = true;
    } else if (arg == "--channels") {
      setMode(options, Mode::kChannels, arg);
    } else if (arg == "--events") {
      setMode(options, Mode::kEvents, arg);
    } else if (arg == "--json") {
      options.json = true;
    } else if (arg == "--gait") {
      setMode(options, Mode::kGait, arg);
    } else if (arg == "--phase-plot") {
      setMode(options, Mode::kPhasePlot, arg);
    } else if (arg == "--compare") {
      options.compare = true;
    } else if (arg == "--actor") {
      options.actor = value(i);
    } else if (arg == "--side") {
      options.side = value(i);
      if (options.side != "left" && options.side != "right") badArgument(arg, "'" + options.side + "' is not left or right");
    } else if (arg == "--root") {
      options.root = value(i);
    } else if (arg == "--csv") {
      setMode(options, Mode::kCsv, arg);
      while (i + 1 < args.size() && args[i + 1].rfind("-", 0) != 0) options.channels.push_back(args[++i]);
      if (options.channels.empty()) badArgument(arg, "needs at least one CHANNEL");
    } else if (arg == "--plot") {
      setMode(options, Mode::kPlot, arg);
      options.plotX = value(i);
      options.plotY = value(i);
    } else if (arg == "-o" || arg == "--output") {
      options.output = value(i);
    } else if (arg == "--from") {
      options.from = parseTime(arg, value(i));
    } else if (arg == "--to") {
      options.to = parseTime(arg, value(i));
    } else if (arg.rfind("-", 0) == 0) {
      badArgument(arg, "unknown option");
    } else if (options.file.empty()) {
      options.file = arg;
    } else {
      badArgument(arg, "only one CACHE.h5 may be given");
    }
  }
  if (options.help) return options;
  if (options.json && options.mode != Mode::kGait) {
    if (options.mode != Mode::kSummary) badArgument("--json", "goes alone or with --gait");
    options.mode = Mode::kJson;
  }
  const Mode mode = options.mode;
  if (options.file.empty()) badArgument("", "needs a CACHE.h5 to inspect");
  if (mode == Mode::kPlot && options.output.empty()) badArgument("--plot", "needs -o FILE.png");
  if (mode == Mode::kPhasePlot && options.output.empty()) badArgument("--phase-plot", "needs -o FILE.png");
  if (!options.output.empty() && mode != Mode::kPlot && mode != Mode::kCsv && mode != Mode::kPhasePlot)
    badArgument("-o", "goes with --csv, --plot or --phase-plot");
  const bool windowed = mode == Mode::kPlot || mode == Mode::kCsv || mode == Mode::kGait || mode == Mode::kPhasePlot;
  if ((options.from || options.to) && !windowed)
    badArgument(options.from ? "--from" : "--to", "goes with --csv, --plot, --gait or --phase-plot");
  if (options.from && options.to && *options.from > *options.to)
    badArgument("--from", "is after --to: the window would be empty");
  if (!options.actor.empty() && mode != Mode::kGait && mode != Mode::kPhasePlot)
    badArgument("--actor", "goes with --gait or --phase-plot");
  if (!options.side.empty() && mode != Mode::kPhasePlot) badArgument("--side", "goes with --phase-plot");
  if (options.compare && mode != Mode::kGait) badArgument("--compare", "goes with --gait");
  if (!options.root.empty() && !options.compare) badArgument("--root", "goes with --gait --compare");
  if (options.side.empty()) options.side = "left";
  return options;
}

// --- text helpers ---------------------------------------------------------------------------

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += char(c);
    } else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// --- channels and columns -------------------------------------------------------------------

// One column of one channel: what --csv prints and --plot draws.
struct Column {
  const SimChannel* channel = nullptr;
  size_t component = 0;
  std::string name() const {
    return channel->scalar ? channel->path : channel->path + "." + channel->components[component];
  }
};

std::vector<Column> allColumns(const std::vector<SimChannel>& channels) {
  std::vector<Column> columns;
  for (const SimChannel& channel : channels)
    for (size_t k = 0; k < channel.components.size(); ++k) columns.push_back({&channel, k});
  return columns;
}

[[noreturn]] void unknownChannel(const std::string& file, const std::string& name,
                                 const std::vector<SimChannel>& channels) {
  std::string best;
  size_t bestDistance = std::string::npos;
  auto consider = [&](const std::string& candidate) {
    const size_t distance = editDistance(name, candidate);
    if (distance < bestDistance) bestDistance = distance, best = candidate;
  };
  for (const SimChannel& channel : channels) consider(channel.path);
  for (const Column& column : allColumns(channels)) consider(column.name());
  std::string message = "unknown channel '" + name + "'";
  if (bestDistance <= std::max<size_t>(3, name.size() / 3)) message += "; did you mean '" + best + "'?";
  throw InputError({file, 0, 0}, "", message + " (athletics inspect --channels lists them)");
}

const SimChannel* findChannel(const std::vector<SimChannel>& channels, const std::string& path) {
  for (const SimChannel& channel : channels)
    if (channel.path == path) return &channel;
  return nullptr;
}

// Every column of CHANNEL, or the one column of CHANNEL.COMPONENT.
std::vector<Column> resolveColumns(const std::string& file, const std::string& spec,
                                   const std::vector<SimChannel>& channels) {
  const std::string name = spec.rfind("/", 0) == 0 ? spec.substr(1) : spec;
  if (const SimChannel* channel = findChannel(channels, name)) {
    std::vector<Column> columns;
    for (size_t k = 0; k < channel->components.size(); ++k) columns.push_back({channel, k});
    return columns;
  }
  const size_t dot = name.rfind('.');
  if (dot != std::string::npos)
    if (const SimChannel* channel = findChannel(channels, name.substr(0, dot))) {
      const auto& components = channel->components;
      const auto found = std::find(components.begin(), components.end(), name.substr(dot + 1));
      if (found != components.end()) return {{channel, size_t(found - components.begin())}};
    }
  unknownChannel(file, name, channels);
}

Column resolveOneColumn(const std::string& file, const std::string& spec,
                        const std::vector<SimChannel>& channels) {
  const std::vector<Column> columns = resolveColumns(file, spec, channels);
  if (columns.size() == 1) return columns[0];
  std::string names;
  for (const Column& column : columns) names += (names.empty() ? "" : ", ") + column.name();
  throw InputError({file, 0, 0}, "", "'" + spec + "' has " + std::to_string(columns.size()) +
                                         " columns; name one of " + names);
}

// The samples whose time lies in [from, to].
std::vector<size_t> selectedSamples(const SimRecording& recording, const Options& options) {
  std::vector<size_t> samples;
  for (size_t i = 0; i < recording.time.size(); ++i) {
    const double t = recording.time[i];
    if ((!options.from || t >= *options.from) && (!options.to || t <= *options.to)) samples.push_back(i);
  }
  return samples;
}

// --- the modes ------------------------------------------------------------------------------

std::string shape(const SimChannel& channel, size_t samples) {
  return "[" + std::to_string(samples) + (channel.scalar ? "" : "," + std::to_string(channel.components.size())) + "]";
}

void printChannels(const SimRecording& recording) {
  const size_t n = recording.time.size();
  for (const SimChannel& channel : listSimChannels(recording)) {
    // A controller signal says what it is after its units: "# the speed aimed for".
    std::printf("%s %s %s%s%s\n", channel.path.c_str(), shape(channel, n).c_str(), channel.units.c_str(),
                channel.description.empty() ? "" : "  # ", channel.description.c_str());
    if (!channel.ints) continue;
    const std::string stateSuffix = "/state";
    // The events table sits beside the state it indexes.
    const std::string actor = channel.path.substr(0, channel.path.size() - stateSuffix.size());
    for (const ActorTrack& track : recording.actors)
      if ("actors/" + track.name == actor)
        std::printf("%s/events [%zu] table: time s, from, to\n", actor.c_str(), track.events.size());
  }
}

void printEvents(const SimRecording& recording) {
  struct Row {
    double time;
    const std::string *actor, *from, *to;
  };
  std::vector<Row> rows;
  for (const ActorTrack& actor : recording.actors)
    for (const StateEvent& event : actor.events) rows.push_back({event.time, &actor.name, &event.from, &event.to});
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.time < b.time; });
  std::printf("%10s  %-12s  %s\n", "time (s)", "actor", "from → to");
  for (const Row& row : rows)
    std::printf("%10.4f  %-12s  %s → %s\n", row.time, row.actor->c_str(), row.from->c_str(), row.to->c_str());
}

struct ActorSummary {
  const ActorTrack* actor;
  std::vector<std::pair<std::string, double>> states;  // visited states, seconds in each
};

// Time in a state is the sum of the sample intervals that start in it, so the states add up
// to the duration.
ActorSummary summarise(const ActorTrack& actor, const std::vector<double>& time) {
  std::map<int32_t, double> seconds;
  for (size_t i = 0; i < actor.state.size() && i < time.size(); ++i)
    seconds[actor.state[i]] += i + 1 < time.size() ? time[i + 1] - time[i] : 0;
  ActorSummary summary{&actor, {}};
  for (const auto& [state, spent] : seconds) {
    const bool named = state >= 0 && size_t(state) < actor.stateNames.size();
    summary.states.emplace_back(named ? actor.stateNames[size_t(state)] : "state " + std::to_string(state), spent);
  }
  return summary;
}

double duration(const SimRecording& recording) {
  return recording.time.empty() ? 0 : recording.time.back() - recording.time.front();
}

void printSummary(const SimRecording& recording) {
  std::printf("shot:          %s\n", recording.shotName.c_str());
  std::printf("tool version:  %s (format version %d)\n", recording.toolVersion.c_str(), recording.formatVersion);
  std::printf("input hash:    %s\n", recording.inputHash.c_str());
  std::printf("duration:      %.4g s, %zu samples at %g Hz\n", duration(recording), recording.time.size(),
              recording.sampleRate);
  for (const ActorTrack& actor : recording.actors) {
    const ActorSummary summary = summarise(actor, recording.time);
    std::printf("\nactor %s: model %s, behaviour %s, mass %g kg\n", actor.name.c_str(), actor.model.c_str(),
                actor.behaviour.c_str(), actor.mass);
    std::printf("  %zu bodies, %zu joints, %zu contacts, %zu events\n", actor.bodies.size(), actor.joints.size(),
                actor.contacts.size(), actor.events.size());
    for (const auto& [name, seconds] : summary.states) std::printf("  %-20s %8.3f s\n", name.c_str(), seconds);
  }
}

void printJson(const SimRecording& recording) {
  std::string out = "{\"shot\": " + jsonString(recording.shotName) +
                    ", \"format_version\": " + std::to_string(recording.formatVersion) +
                    ", \"tool_version\": " + jsonString(recording.toolVersion) +
                    ", \"input_hash\": " + jsonString(recording.inputHash) +
                    ", \"duration\": " + format("%.9g", duration(recording)) +
                    ", \"sample_rate\": " + format("%.9g", recording.sampleRate) +
                    ", \"samples\": " + std::to_string(recording.time.size()) + ", \"actors\": [";
  for (size_t a = 0; a < recording.actors.size(); ++a) {
    const ActorTrack& actor = recording.actors[a];
    out += std::string(a ? ", " : "") + "{\"name\": " + jsonString(actor.name) +
           ", \"model\": " + jsonString(actor.model) + ", \"behaviour\": " + jsonString(actor.behaviour) +
           ", \"mass\": " + format("%.9g", actor.mass) + ", \"bodies\": " + std::to_string(actor.bodies.size()) +
           ", \"joints\": " + std::to_string(actor.joints.size()) +
           ", \"contacts\": " + std::to_string(actor.contacts.size()) + ", \"states\": {";
    const ActorSummary summary = summarise(actor, recording.time);
    for (size_t s = 0; s < summary.states.size(); ++s)
      out += std::string(s ? ", " : "") + jsonString(summary.states[s].first) + ": " +
             format("%.9g", summary.states[s].second);
    out += "}, \"events\": " + std::to_string(actor.events.size()) + "}";
  }
  std::printf("%s]}\n", out.c_str());
}

void writeOutput(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return;
  }
  writeFileAtomically(path, [&](const std::string& temporary) {
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    const bool ok = file && std::fwrite(text.data(), 1, text.size(), file) == text.size();
    if (file && std::fclose(file) != 0) throw RunError("cannot write " + temporary);
    if (!ok) throw RunError("cannot write " + temporary);
  });
}

void writeCsv(const SimRecording& recording, const Options& options) {
  const std::vector<SimChannel> channels = listSimChannels(recording);
  std::vector<Column> columns;
  for (const std::string& spec : options.channels)
    for (const Column& column : resolveColumns(options.file, spec, channels)) columns.push_back(column);
  std::string text = "time";
  for (const Column& column : columns) text += "," + column.name();
  text += "\n";
  for (size_t i : selectedSamples(recording, options)) {
    text += format("%.9g", recording.time[i]);
    for (const Column& column : columns) text += "," + format("%.9g", column.channel->at(i, column.component));
    text += "\n";
  }
  writeOutput(options.output, text);
}

// Values of one column for the plot, in degrees when the channel is an angle.
struct Axis {
  std::vector<double> values;
  std::string label;
};

Axis plotAxis(const Column& column, const std::vector<size_t>& samples) {
  const bool angle = column.channel->units == "rad";
  const double scale = angle ? 180 / M_PI : 1;
  Axis axis{{}, column.name() + " (" + (angle ? "deg" : column.channel->units) + ")"};
  for (size_t i : samples) axis.values.push_back(scale * column.channel->at(i, column.component));
  return axis;
}

void writePlot(const SimRecording& recording, const Options& options) {
  const std::vector<SimChannel> channels = listSimChannels(recording);
  const std::vector<size_t> samples = selectedSamples(recording, options);
  const Axis x = plotAxis(resolveOneColumn(options.file, options.plotX, channels), samples);
  const Axis y = plotAxis(resolveOneColumn(options.file, options.plotY, channels), samples);
  LinePlot plot;
  plot.title = recording.shotName;
  plot.xLabel = x.label;
  plot.yLabel = y.label;
  plot.series.push_back({x.values, y.values, {}, {}});
  writeLinePlotPng(options.output, plot);
  std::printf("wrote %s (%zu samples)\n", options.output.c_str(), samples.size());
}

// --- gait report and phase plot -----------------------------------------------------------

// 0 for a left foot segment (foot_l, toes_l), 1 for a right one, -1 for any other body.
int footSide(const std::string& body) {
  const bool foot = body.rfind("foot", 0) == 0 || body.rfind("toes", 0) == 0;
  if (!foot || body.size() < 2) return -1;
  const std::string suffix = body.substr(body.size() - 2);
  return suffix == "_l" ? gait::kLeft : suffix == "_r" ? gait::kRight : -1;
}

double bodyWeight(const SimRecording& recording, const ActorTrack& actor) {
  const auto& g = recording.gravity;
  return actor.mass * std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}

// The arrays the analysis needs, from the cache: per foot the summed vertical force and the
// lowest point of its contact spheres (where it meets the ground first at touchdown).
gait::GaitInput gaitInput(const std::string& file, const SimRecording& recording, const ActorTrack& actor) {
  gait::GaitInput input;
  const size_t n = recording.time.size();
  input.time = recording.time;
  input.comVelocity = actor.comVelocity;
  input.forceThreshold = kStanceFractionOfWeight * bodyWeight(recording, actor);
  for (int foot = 0; foot < 2; ++foot) {
    std::vector<const ContactTrack*> contacts;
    for (const ContactTrack& contact : actor.contacts)
      if (footSide(contact.body) == foot) contacts.push_back(&contact);
    if (contacts.empty())
      throw InputError({file, 0, 0}, "", "actor '" + actor.name + "' has no contact spheres on a " + gait::footName(foot) +
                                             " foot segment (foot_" + (foot ? "r" : "l") + " or toes_" + (foot ? "r" : "l") +
                                             "): no gait to report");
    std::vector<double>& force = input.force[size_t(foot)];
    std::vector<double>& position = input.position[size_t(foot)];
    force.assign(n, 0);
    position.assign(3 * n, 0);
    for (size_t i = 0; i < n; ++i) {
      const ContactTrack* lowest = contacts[0];
      for (const ContactTrack* contact : contacts) {
        force[i] += contact->force[3 * i + 2];
        if (contact->position[3 * i + 2] < lowest->position[3 * i + 2]) lowest = contact;
      }
      for (int k = 0; k < 3; ++k) position[3 * i + size_t(k)] = lowest->position[3 * i + size_t(k)];
    }
  }
  return input;
}

std::vector<const ActorTrack*> gaitActors(const SimRecording& recording, const Options& options) {
  std::vector<const ActorTrack*> actors;
  for (const ActorTrack& actor : recording.actors)
    if (options.actor.empty() ? actor.behaviour == "run" : actor.name == options.actor) actors.push_back(&actor);
  if (!actors.empty()) return actors;
  std::string names;
  for (const ActorTrack& actor : recording.actors) names += (names.empty() ? "" : ", ") + actor.name + " (" + actor.behaviour + ")";
  if (!options.actor.empty())
    throw InputError({options.file, 0, 0}, "--actor", "no actor '" + options.actor + "' in the cache; it has " + names);
  throw InputError({options.file, 0, 0}, "", "no actor with behaviour run in the cache (it has " + names +
                                                 "); name one with --actor");
}

std::string jsonNumber(double value) { return std::isfinite(value) ? format("%.9g", value) : "null"; }

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

struct GaitQuantity {
  const char* key;    // JSON key and reference-table quantity
  const char* label;  // text report
  int decimals;
  gait::Statistic gait::Summary::*statistic;
};
const GaitQuantity kGaitQuantities[] = {
    {"stance", "stance (s)", 3, &gait::Summary::stance},
    {"flight", "flight (s)", 3, &gait::Summary::flight},
    {"step_time", "step time (s)", 3, &gait::Summary::duration},
    {"step_frequency", "step frequency (1/s)", 2, &gait::Summary::frequency},
    {"step_length", "step length (m)", 3, &gait::Summary::length},
    {"stride_length", "stride length (m)", 3, &gait::Summary::strideLength},
    {"step_width", "step width (m)", 3, &gait::Summary::width},
    {"speed", "speed (m/s)", 2, &gait::Summary::speed},
};

struct ActorGait {
  const ActorTrack* actor;
  double threshold;
  gait::GaitAnalysis analysis;
  gait::Summary summary;
};

// The reference row nearest the measured speed (the mean step speed, else the COM speed).
const gait::ReferenceRow* nearestReference(const gait::ReferenceTable& table, const gait::Summary& summary) {
  const double speed = std::isfinite(summary.speed.mean) ? summary.speed.mean : summary.comSpeed;
  const gait::ReferenceRow* nearest = nullptr;
  for (const gait::ReferenceRow& row : table.rows)
    if (!nearest || std::abs(row.speed - speed) < std::abs(nearest->speed - speed)) nearest = &row;
  return nearest;
}

const gait::ReferenceValue* referenceValue(const gait::ReferenceRow& row, const std::string& quantity) {
  for (const gait::ReferenceValue& value : row.values)
    if (value.quantity == quantity) return &value;
  return nullptr;
}

void printGaitText(const ActorGait& g, const gait::ReferenceTable* table, const std::string& tablePath) {
  const gait::Summary& summary = g.summary;
  std::printf("actor %s (%s, %g kg): stance while a foot carries > %.1f N (%g%% of body weight)\n",
              g.actor->name.c_str(), g.actor->behaviour.c_str(), g.actor->mass, g.threshold, 100 * kStanceFractionOfWeight);
  std::printf("%4s  %-5s  %9s  %9s  %9s  %7s  %7s  %8s  %7s  %7s  %7s  %6s\n", "step", "foot", "touchdown", "liftoff",
              "next td", "stance", "flight", "freq", "length", "stride", "width", "speed");
  std::printf("%4s  %-5s  %9s  %9s  %9s  %7s  %7s  %8s  %7s  %7s  %7s  %6s\n", "", "", "(s)", "(s)", "(s)", "(s)", "(s)",
              "(1/s)", "(m)", "(m)", "(m)", "(m/s)");
  int number = 0;
  for (const gait::Step& step : g.analysis.steps) {
    const bool inside = step.touchdown >= summary.from && step.nextTouchdown <= summary.to;
    std::printf("%4d%s %-5s  %9s  %9s  %9s  %7s  %7s  %8s  %7s  %7s  %7s  %6s\n", ++number, inside ? " " : "*",
                gait::footName(step.foot), fixed(step.touchdown, 4).c_str(), fixed(step.liftoff, 4).c_str(),
                fixed(step.nextTouchdown, 4).c_str(), fixed(step.stance, 3).c_str(), fixed(step.flight, 3).c_str(),
                fixed(step.frequency, 2).c_str(), fixed(step.length, 3).c_str(), fixed(step.strideLength, 3).c_str(),
                fixed(step.width, 3).c_str(), fixed(step.speed, 2).c_str());
  }
  if (number == 0) std::printf("  (no step: no touchdown was followed by the other foot's)\n");
  std::printf("summary over %.3f-%.3f s%s: %d steps, %d with double support (flight < 0); touchdowns followed by "
              "the same foot's: %d\n",
              summary.from, summary.to, number > summary.steps ? " (* = outside the window)" : "", summary.steps,
              summary.doubleSupportSteps, summary.unpairedTouchdowns);
  std::printf("  %-22s %8s %8s %4s\n", "", "mean", "sd", "n");
  for (const GaitQuantity& q : kGaitQuantities) {
    const gait::Statistic& s = summary.*q.statistic;
    std::printf("  %-22s %8s %8s %4d\n", q.label, fixed(s.mean, q.decimals).c_str(), fixed(s.sd, q.decimals).c_str(), s.count);
  }
  std::printf("  mean horizontal COM speed over the window: %s m/s\n", fixed(summary.comSpeed, 2).c_str());
  if (!table) return;
  const gait::ReferenceRow* row = nearestReference(*table, summary);
  if (!row) return;
  std::printf("compared with published human running (%s), the row nearest our speed: %g m/s\n", tablePath.c_str(),
              row->speed);
  std::printf("  %-22s %20s %9s  %s\n", "", "ours (mean +- sd)", "human", "source");
  std::vector<std::string> sources;
  for (const GaitQuantity& q : kGaitQuantities) {
    const gait::ReferenceValue* human = referenceValue(*row, q.key);
    if (!human) continue;
    const gait::Statistic& s = summary.*q.statistic;
    const std::string ours = fixed(s.mean, q.decimals) + " +- " + fixed(s.sd, q.decimals);
    std::printf("  %-22s %20s %9s  %s\n", q.label, ours.c_str(), fixed(human->value, q.decimals).c_str(),
                human->source.c_str());
    if (std::find(sources.begin(), sources.end(), human->source) == sources.end()) sources.push_back(human->source);
    if (!human->note.empty()) std::printf("  %-22s %20s %9s  (%s)\n", "", "", "", human->note.c_str());
  }
  for (const std::string& key : sources)
    for (const auto& [name, citation] : table->sources)
      if (name == key) std::printf("  %s: %s\n", name.c_str(), citation.c_str());
}

std::string gaitJson(const ActorGait& g, const gait::ReferenceTable* table) {
  std::string out = "{\"name\": " + jsonString(g.actor->name) + ", \"behaviour\": " + jsonString(g.actor->behaviour) +
                    ", \"mass\": " + jsonNumber(g.actor->mass) + ", \"force_threshold\": " + jsonNumber(g.threshold) +
                    ", \"stances\": [";
  for (size_t k = 0; k < g.analysis.stances.size(); ++k) {
    const gait::Stance& stance = g.analysis.stances[k];
    out += std::string(k ? ", " : "") + "{\"foot\": " + jsonString(gait::footName(stance.foot)) +
           ", \"touchdown\": " + jsonNumber(stance.touchdown) + ", \"liftoff\": " + jsonNumber(stance.liftoff) +
           ", \"touchdown_point\": [" + jsonNumber(stance.touchdownPoint[0]) + ", " +
           jsonNumber(stance.touchdownPoint[1]) + "]}";
  }
  out += "], \"steps\": [";
  for (size_t k = 0; k < g.analysis.steps.size(); ++k) {
    const gait::Step& step = g.analysis.steps[k];
    out += std::string(k ? ", " : "") + "{\"foot\": " + jsonString(gait::footName(step.foot)) +
           ", \"touchdown\": " + jsonNumber(step.touchdown) + ", \"liftoff\": " + jsonNumber(step.liftoff) +
           ", \"next_touchdown\": " + jsonNumber(step.nextTouchdown) + ", \"stance\": " + jsonNumber(step.stance) +
           ", \"flight\": " + jsonNumber(step.flight) + ", \"step_time\": " + jsonNumber(step.duration) +
           ", \"step_frequency\": " + jsonNumber(step.frequency) + ", \"step_length\": " + jsonNumber(step.length) +
           ", \"stride_length\": " + jsonNumber(step.strideLength) + ", \"step_width\": " + jsonNumber(step.width) +
           ", \"speed\": " + jsonNumber(step.speed) + "}";
  }
  const gait::Summary& summary = g.summary;
  out += "], \"summary\": {\"from\": " + jsonNumber(summary.from) + ", \"to\": " + jsonNumber(summary.to) +
         ", \"steps\": " + std::to_string(summary.steps) +
         ", \"double_support_steps\": " + std::to_string(summary.doubleSupportSteps) +
         ", \"unpaired_touchdowns\": " + std::to_string(summary.unpairedTouchdowns) +
         ", \"com_speed\": " + jsonNumber(summary.comSpeed);
  for (const GaitQuantity& q : kGaitQuantities) {
    const gait::Statistic& s = summary.*q.statistic;
    out += std::string(", ") + jsonString(q.key) + ": {\"mean\": " + jsonNumber(s.mean) + ", \"sd\": " + jsonNumber(s.sd) +
           ", \"n\": " + std::to_string(s.count) + "}";
  }
  out += "}";
  if (table)
    if (const gait::ReferenceRow* row = nearestReference(*table, summary)) {
      out += ", \"human\": {\"speed\": " + jsonNumber(row->speed);
      for (const gait::ReferenceValue& value : row->values)
        out += ", " + jsonString(value.quantity) + ": {\"value\": " + jsonNumber(value.value) +
               ", \"source\": " + jsonString(value.source) + "}";
      out += "}";
    }
  return out + "}";
}

void reportGait(const SimRecording& recording, const Options& options) {
  std::optional<gait::ReferenceTable> table;
  const std::string tablePath =
      (options.root.empty() ? defaultProjectRoot() : options.root) + "/assets/reference/human_running.yaml";
  if (options.compare) table = gait::readReferenceTable(tablePath);
  const double from = options.from.value_or(recording.time.empty() ? 0 : recording.time.front());
  const double to = options.to.value_or(recording.time.empty() ? 0 : recording.time.back());
  std::string json = "{\"shot\": " + jsonString(recording.shotName) + ", \"actors\": [";
  bool first = true;
  for (const ActorTrack* actor : gaitActors(recording, options)) {
    const gait::GaitInput input = gaitInput(options.file, recording, *actor);
    ActorGait g{actor, input.forceThreshold, gait::analyseGait(input), {}};
    g.summary = gait::summariseGait(g.analysis, input, from, to);
    if (options.json) {
      json += (first ? "" : ", ") + gaitJson(g, table ? &*table : nullptr);
    } else {
      if (!first) std::printf("\n");
      printGaitText(g, table ? &*table : nullptr, tablePath);
    }
    first = false;
  }
  if (options.json) std::printf("%s]}\n", json.c_str());
}

// Column `dof` of a joint's angle, linearly interpolated at time t.
double angleAt(const std::vector<double>& time, const JointTrack& joint, size_t dof, double t) {
  const size_t upper = std::min(size_t(std::lower_bound(time.begin(), time.end(), t) - time.begin()), time.size() - 1);
  const size_t lower = upper == 0 ? 0 : upper - 1;
  const double a = joint.angle[lower * size_t(joint.dof) + dof], b = joint.angle[upper * size_t(joint.dof) + dof];
  const double span = time[upper] - time[lower];
  return span > 0 ? a + std::clamp((t - time[lower]) / span, 0.0, 1.0) * (b - a) : b;
}

// The joint JOINT and the column of its DOF named DOF (or its only DOF when DOF is empty).
std::pair<const JointTrack*, size_t> jointColumn(const std::string& file, const ActorTrack& actor, const std::string& joint,
                                                 const std::string& dof) {
  for (const JointTrack& track : actor.joints) {
    if (track.name != joint) continue;
    for (size_t k = 0; k < track.dofNames.size(); ++k)
      if (track.dofNames[k] == dof || (dof.empty() && track.dofNames.size() == 1)) return {&track, k};
  }
  throw InputError({file, 0, 0}, "", "actor '" + actor.name + "' has no joint " + joint + (dof.empty() ? "" : " with DOF " + dof) +
                                         ": the phase plot needs the man's or woman's legs (hip_l/_r, knee_l/_r)");
}

// Marker colours of the phase plot (the tests look for them).
const Rgb kTouchdownColor{214, 39, 40}, kLiftoffColor{44, 160, 44}, kNextTouchdownColor{255, 127, 14};

void writePhasePlot(const SimRecording& recording, const Options& options) {
  const ActorTrack& actor = *gaitActors(recording, options).front();
  const int foot = options.side == "right" ? gait::kRight : gait::kLeft;
  const std::string s = foot == gait::kRight ? "r" : "l";
  // Flexion positive for both joints, as gait plots draw them: the model's hip pitch is
  // negative in flexion (a rotation about +Y swings the leg back), its knee positive.
  const auto [hip, hipColumn] = jointColumn(options.file, actor, "hip_" + s, "hip_" + s + "_pitch");
  const auto [knee, kneeColumn] = jointColumn(options.file, actor, "knee_" + s, "");

  const gait::GaitInput input = gaitInput(options.file, recording, actor);
  const gait::GaitAnalysis analysis = gait::analyseGait(input);
  std::vector<const gait::Stance*> stances;
  for (const gait::Stance& stance : analysis.stances)
    if (stance.foot == foot && std::isfinite(stance.touchdown)) stances.push_back(&stance);
  const gait::Stance* begin = nullptr;
  const gait::Stance* end = nullptr;
  for (size_t k = 0; k + 1 < stances.size() && !begin; ++k)
    if ((!options.from || stances[k]->touchdown >= *options.from) && (!options.to || stances[k + 1]->touchdown <= *options.to))
      begin = stances[k], end = stances[k + 1];
  if (!begin) {
    std::string touchdowns;
    for (const gait::Stance* stance : stances) touchdowns += (touchdowns.empty() ? "" : ", ") + fixed(stance->touchdown, 3);
    throw InputError({options.file, 0, 0}, "--phase-plot",
                     "no complete " + options.side + " stride (touchdown to the next " + options.side + " touchdown) of '" +
                         actor.name + "'" + (options.from ? " after " + fixed(*options.from, 3) + " s" : "") +
                         (options.to ? " before " + fixed(*options.to, 3) + " s" : "") + "; its " + options.side +
                         " touchdowns: " + (touchdowns.empty() ? "none" : touchdowns + " s"));
  }
  const double degrees = 180 / M_PI;
  auto hipAt = [&, hip = hip, hipColumn = hipColumn](double t) { return -degrees * angleAt(recording.time, *hip, hipColumn, t); };
  auto kneeAt = [&, knee = knee, kneeColumn = kneeColumn](double t) { return degrees * angleAt(recording.time, *knee, kneeColumn, t); };
  PlotSeries curve;
  curve.color = {31, 119, 180};
  curve.label = "simulation, " + options.side + " leg";
  std::vector<double> times{begin->touchdown};
  for (double t : recording.time)
    if (t > begin->touchdown && t < end->touchdown) times.push_back(t);
  times.push_back(end->touchdown);
  for (double t : times) {
    curve.x.push_back(hipAt(t));
    curve.y.push_back(kneeAt(t));
  }
  LinePlot plot;
  plot.title = recording.shotName + ": " + actor.name + ", " + options.side + " stride " + fixed(begin->touchdown, 3) + "-" +
               fixed(end->touchdown, 3) + " s";
  plot.xLabel = "hip flexion (deg)";
  plot.yLabel = "knee flexion (deg)";
  plot.series.push_back(curve);
  // The stride need not close (the gait is not exactly periodic), so its two ends look different.
  plot.markers.push_back({hipAt(begin->touchdown), kneeAt(begin->touchdown), MarkerShape::kDisc, kTouchdownColor, "touchdown"});
  plot.markers.push_back({hipAt(begin->liftoff), kneeAt(begin->liftoff), MarkerShape::kSquare, kLiftoffColor, "liftoff"});
  plot.markers.push_back({hipAt(end->touchdown), kneeAt(end->touchdown), MarkerShape::kDisc, kNextTouchdownColor,
                          "next touchdown", 7});
  writeLinePlotPng(options.output, plot);
  std::printf("wrote %s: %s stride of %s, touchdown %.4f s, liftoff %.4f s, next touchdown %.4f s (%zu points)\n",
              options.output.c_str(), options.side.c_str(), actor.name.c_str(), begin->touchdown, begin->liftoff,
              end->touchdown, times.size());
}

}  // namespace

int runInspect(const std::vector<std::string>& args) {
  const Options options = parseOptions(args);
  if (options.help) {
    std::fputs(kInspectUsage, stdout);
    return kExitOk;
  }
  const SimRecording recording = readSimCache(options.file);
  switch (options.mode) {
    case Mode::kSummary: printSummary(recording); break;
    case Mode::kChannels: printChannels(recording); break;
    case Mode::kEvents: printEvents(recording); break;
    case Mode::kJson: printJson(recording); break;
    case Mode::kCsv: writeCsv(recording, options); break;
    case Mode::kPlot: writePlot(recording, options); break;
    case Mode::kGait: reportGait(recording, options); break;
    case Mode::kPhasePlot: writePhasePlot(recording, options); break;
  }
  return kExitOk;
}

}  // namespace athletics::cli
