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
#include "../src/plot_png.hpp"  // pipeline/src is private to the library

namespace athletics::cli {
namespace {

const char* kInspectUsage =
    "usage: athletics inspect CACHE.h5 [OPTION]\n"
    "\n"
    "With no option, prints a summary: shot, versions, input hash, duration, and per actor its\n"
    "model, behaviour, mass, bodies, joints, contacts, the states visited and the time in each.\n"
    "\n"
    "options:\n"
    "  --channels                 list every channel with its shape and units\n"
    "  --events                   list the controller state transitions\n"
    "  --json                     the summary as JSON\n"
    "  --csv CHANNEL... [-o FILE] the channels' samples as CSV (stdout, or FILE written atomically)\n"
    "  --plot X Y -o FILE.png     plot Y against X; X and Y are `time`, a one-column channel or\n"
    "                             CHANNEL.COMPONENT (e.g. actors/anna/joints/hip_l/angle.hip_l_pitch);\n"
    "                             angles are shown in degrees\n"
    "  --from T0 --to T1          with --csv or --plot, only the samples with T0 <= time <= T1\n"
    "  -h, --help                 this text\n"
    "\n"
    "Channel names are as --channels lists them; a leading slash is optional.\n";

enum class Mode { kSummary, kChannels, kEvents, kJson, kCsv, kPlot };

struct Options {
  std::string file;
  Mode mode = Mode::kSummary;
  bool help = false;
  std::vector<std::string> channels;  // --csv
  std::string plotX, plotY;           // --plot
  std::string output;                 // -o
  std::optional<double> from, to;     // s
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
  if (options.mode != Mode::kSummary) badArgument(option, "only one of --channels, --events, --json, --csv, --plot");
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
      setMode(options, Mode::kJson, arg);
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
  if (options.file.empty()) badArgument("", "needs a CACHE.h5 to inspect");
  if (options.mode == Mode::kPlot && options.output.empty()) badArgument("--plot", "needs -o FILE.png");
  if (!options.output.empty() && options.mode != Mode::kPlot && options.mode != Mode::kCsv)
    badArgument("-o", "goes with --csv or --plot");
  if ((options.from || options.to) && options.mode != Mode::kPlot && options.mode != Mode::kCsv)
    badArgument(options.from ? "--from" : "--to", "goes with --csv or --plot");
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
    std::printf("%s %s %s\n", channel.path.c_str(), shape(channel, n).c_str(), channel.units.c_str());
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
  plot.series.push_back({x.values, y.values, {}});
  writeLinePlotPng(options.output, plot);
  std::printf("wrote %s (%zu samples)\n", options.output.c_str(), samples.size());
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
  }
  return kExitOk;
}

}  // namespace athletics::cli
