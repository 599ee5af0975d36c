// Shot loading and validation. The schema is documented in shots/README.md; keep the two in
// step. Layout of this file:
//   1. text checks before parsing (empty, binary, not UTF-8)
//   2. a small typed reader layer over yaml-cpp nodes (Value, Map, Range) that turns every
//      problem into an InputError at the offending node with its key path
//   3. project assets the shot refers to (models, their segments, behaviour poses)
//   4. the behaviour table: which choreography parameters each behaviour takes
//   5. the schema itself, one function per block
//   6. simInputsCanonical
#include "athletics/shot.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "athletics/errors.hpp"
#include "athletics/path.hpp"

namespace athletics {
namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

// ---------------------------------------------------------------------------------------------
// Formatting helpers for messages.

// 10000 → "10000", 1e9 → "1e9", 0.001 → "0.001": short and exact enough for a message.
std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  std::string s = text;
  const auto e = s.find('e');
  if (e != std::string::npos) {  // "1e+09" → "1e9", "1e-06" → "1e-6"
    std::string exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent = exponent.substr(exponent[0] == '+' || exponent[0] == '-' ? 1 : 0);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    s = s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
  }
  return s;
}

std::string joinQuoted(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "'" : ", '") + word + "'";
  return text.empty() ? "(none)" : text;
}

// Optimal string alignment distance: Levenshtein plus adjacent transpositions, so that
// "frmaes" is one edit from "frames".
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// " did you mean 'X'?" when one allowed word is close enough to be the intended one.
std::string didYouMean(const std::string& word, const std::vector<std::string>& allowed) {
  const std::size_t limit = word.size() <= 3 ? 1 : word.size() <= 6 ? 2 : 3;
  std::string best;
  std::size_t bestDistance = limit + 1;
  std::size_t bestPrefix = 0;
  for (const auto& candidate : allowed) {
    const std::size_t distance = editDistance(word, candidate);
    // On a tie, the candidate that starts like the word ("wman": 'woman' over 'man').
    std::size_t prefix = 0;
    while (prefix < word.size() && prefix < candidate.size() && word[prefix] == candidate[prefix]) ++prefix;
    if (distance <= limit && (distance < bestDistance || (distance == bestDistance && prefix > bestPrefix))) {
      bestDistance = distance, best = candidate, bestPrefix = prefix;
    }
  }
  return best.empty() ? "" : " did you mean '" + best + "'?";
}

// "unknown model 'wman'; did you mean 'woman'? allowed: 'man', 'woman'"
std::string unknownChoice(const std::string& what, const std::string& word,
                          const std::vector<std::string>& allowed) {
  std::string message = "unknown " + what + " '" + word + "';";
  message += didYouMean(word, allowed);
  return message + " allowed: " + joinQuoted(allowed);
}

bool isIdentifier(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// ---------------------------------------------------------------------------------------------
// 1. Text checks before parsing. yaml-cpp accepts NUL bytes and invalid UTF-8 silently or
// fails with a confusing message, so a binary file is reported here, at its first bad byte.

SourceLocation locationOfOffset(const std::string& file, const std::string& text, std::size_t offset) {
  SourceLocation where{file, 1, 1};
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++where.column;  // count characters, not UTF-8 continuation bytes
    }
  }
  return where;
}

// Offset of the first byte that is not part of a valid UTF-8 sequence, or npos.
std::size_t firstInvalidUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t length = byte < 0x80 ? 1 : (byte >> 5) == 0x6 ? 2 : (byte >> 4) == 0xE ? 3
                                       : (byte >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + length > text.size()) return i;
    std::uint32_t codePoint = length == 1 ? byte : byte & (0x7F >> length);
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return i;
      codePoint = (codePoint << 6) | (next & 0x3F);
    }
    const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (codePoint < smallest[length] || codePoint > 0x10FFFF ||
        (codePoint >= 0xD800 && codePoint <= 0xDFFF)) {
      return i;  // overlong encoding, beyond Unicode, or a UTF-16 surrogate
    }
    i += length;
  }
  return std::string::npos;
}

std::string readShotText(const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) {
    throw InputError({path, 0, 0}, "", "no such file (paths are relative to the current directory)");
  }
  if (fs::is_directory(path, error)) throw InputError({path, 0, 0}, "", "is a directory, not a shot file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "", "cannot open the file for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string text = bytes.str();
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw InputError(locationOfOffset(path, text, nul), "",
                     "NUL byte: this is a binary file, not a shot; a shot is UTF-8 YAML text");
  }
  if (const auto bad = firstInvalidUtf8(text); bad != std::string::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw InputError(locationOfOffset(path, text, bad), "",
                     std::string("invalid UTF-8 (byte ") + byte + "); a shot is UTF-8 YAML text");
  }
  return text;
}

// ---------------------------------------------------------------------------------------------
// 2. The typed reader layer.

// An allowed interval for a number, in the unit the YAML uses (degrees for angles).
struct Range {
  double min = -kInf;
  double max = kInf;
  std::string unit;             // "" for unitless; printed after every number
  bool minExclusive = false;    // (min, max] instead of [min, max]
  std::string why;              // why these are the limits, for the message ("the runner's speeds")

  static Range any(std::string unit) { return {-kInf, kInf, std::move(unit), false, {}}; }
  static Range atLeast(double min, std::string unit) { return {min, kInf, std::move(unit), false, {}}; }
  static Range above(double min, std::string unit) { return {min, kInf, std::move(unit), true, {}}; }
  static Range between(double min, double max, std::string unit) { return {min, max, std::move(unit), false, {}}; }
  Range because(std::string reason) const {
    Range range = *this;
    range.why = std::move(reason);
    return range;
  }

  bool contains(double v) const { return (minExclusive ? v > min : v >= min) && v <= max; }
  std::string withUnit(double v) const { return formatNumber(v) + (unit.empty() ? "" : " " + unit); }
  std::string describe() const {
    if (max == kInf) return (minExclusive ? "> " : "≥ ") + withUnit(min);
    if (min == -kInf) return "≤ " + withUnit(max);
    return (minExclusive ? "> " + withUnit(min) + " and ≤ " + withUnit(max)
                         : formatNumber(min) + "–" + withUnit(max));
  }
};

std::string describeNode(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "nothing";
  }
}

class Map;

// A node of the shot with its key path ("actors[0].start.heading") and a location to blame.
class Value {
 public:
  Value(const std::string& file, YAML::Node node, std::string path, YAML::Mark fallback)
      : file_(&file), node_(std::move(node)), path_(std::move(path)), fallback_(fallback) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }

  // A null value ("key:" with nothing after it) has no useful mark of its own: blame the key.
  SourceLocation where() const {
    const YAML::Mark mark = node_.IsDefined() && !node_.IsNull() && node_.Mark().line >= 0
                                ? node_.Mark() : fallback_;
    if (mark.line < 0) return {*file_, 0, 0};
    return {*file_, mark.line + 1, mark.column + 1};
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where(), path_, what); }
  [[noreturn]] void expected(const std::string& what) const {
    fail("expected " + what + ", got " + describeNode(node_));
  }

  std::string text() const {
    if (!node_.IsScalar()) expected("a string");
    return node_.Scalar();
  }
  std::string identifier() const {
    const std::string s = text();
    if (!isIdentifier(s)) fail("'" + s + "' is not a valid name: use lowercase letters, digits and _");
    return s;
  }
  // One of `allowed`; `what` names the kind of word in the message ("camera type").
  std::string choice(const std::vector<std::string>& allowed, const std::string& what) const {
    const std::string s = text();
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) fail(unknownChoice(what, s, allowed));
    return s;
  }
  bool boolean() const {
    bool value = false;
    if (!node_.IsScalar() || node_.Tag() == "!" || !YAML::convert<bool>::decode(node_, value)) {
      expected("true or false");
    }
    return value;
  }
  double number(const Range& range) const {
    double value = 0;
    // A quoted scalar ("5") is a string to YAML; accepting it would hide a mistake.
    if (!node_.IsScalar() || node_.Tag() == "!" || !YAML::convert<double>::decode(node_, value)) {
      expected("a number" + std::string(range.unit.empty() ? "" : " in " + range.unit));
    }
    if (!std::isfinite(value)) fail("'" + node_.Scalar() + "' is not a finite number; allowed: " + range.describe());
    if (!range.contains(value)) {
      fail(range.withUnit(value) + " is out of range; allowed: " + range.describe() +
           (range.why.empty() ? "" : " (" + range.why + ")"));
    }
    return value;
  }
  double angleRad(const Range& degrees) const { return number(degrees) * kRadPerDeg; }
  int integer(const Range& range) const {
    long long value = 0;
    if (!node_.IsScalar() || node_.Tag() == "!" || !YAML::convert<long long>::decode(node_, value)) {
      double real = 0;
      if (node_.IsScalar() && node_.Tag() != "!" && YAML::convert<double>::decode(node_, real)) {
        fail("expected a whole number, got " + describeNode(node_));
      }
      expected("a whole number");
    }
    if (!range.contains(double(value))) {
      fail(range.withUnit(double(value)) + " is out of range; allowed: " + range.describe());
    }
    return int(value);
  }

  std::vector<Value> items() const {
    if (!node_.IsSequence()) expected("a list");
    std::vector<Value> out;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      out.emplace_back(*file_, node_[i], path_ + "[" + std::to_string(i) + "]", node_.Mark());
    }
    return out;
  }
  // A list of `minCount`..`maxCount` numbers, each in `range`.
  std::vector<double> numbers(std::size_t minCount, std::size_t maxCount, const Range& range) const {
    if (!node_.IsSequence()) expected(countText(minCount, maxCount) + " as a list [..]");
    if (node_.size() < minCount || node_.size() > maxCount) {
      fail("expected " + countText(minCount, maxCount) + ", got " + std::to_string(node_.size()));
    }
    std::vector<double> out;
    for (const Value& item : items()) out.push_back(item.number(range));
    return out;
  }
  Vec3 vec3(const Range& range) const {
    const auto v = numbers(3, 3, range);
    return {v[0], v[1], v[2]};
  }
  // A direction: any length but zero.
  Vec3 direction() const {
    const Vec3 v = vec3(Range::any(""));
    if (v[0] == 0 && v[1] == 0 && v[2] == 0) fail("a direction cannot be [0, 0, 0]");
    return v;
  }

  Map map(const std::vector<std::string>& allowedKeys, const std::string& context = "") const;
  // One key of a mapping, before its keys are checked: for a `type` that decides which other
  // keys the mapping allows. Empty if this is not a mapping or has no such key.
  std::optional<Value> peek(const std::string& key) const {
    if (!node_.IsMap() || !node_[key].IsDefined()) return std::nullopt;
    return Value(*file_, node_[key], path_.empty() ? key : path_ + "." + key, node_.Mark());
  }

 private:
  static std::string countText(std::size_t minCount, std::size_t maxCount) {
    return (minCount == maxCount ? std::to_string(minCount)
                                 : std::to_string(minCount) + " to " + std::to_string(maxCount)) +
           " numbers";
  }

  const std::string* file_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark fallback_;
};

// A mapping whose keys have been checked: no duplicates, none outside `allowedKeys`.
class Map {
 public:
  // `context` (" for a look_at camera") says why the allowed keys are what they are.
  Map(const Value& self, const std::vector<std::string>& allowedKeys, const std::string& context = "")
      : self_(self) {
    if (!self.node().IsMap()) self.expected("a mapping (key: value lines)");
    for (const auto& entry : self.node()) {
      const YAML::Node keyNode = entry.first;
      const std::string key = keyNode.IsScalar() ? keyNode.Scalar() : "";
      Value keyValue(self.file(), keyNode, childPath(key), keyNode.Mark());
      if (!keyNode.IsScalar()) keyValue.fail("a key must be a plain word");
      for (const auto& [seen, value] : entries_) {
        if (seen == key) {
          keyValue.fail("duplicate key '" + key + "' (first given on line " +
                        std::to_string(value.first.where().line) + ")");
        }
      }
      if (std::find(allowedKeys.begin(), allowedKeys.end(), key) == allowedKeys.end()) {
        keyValue.fail("unknown key '" + key + "'" + context + ";" + didYouMean(key, allowedKeys) +
                      " allowed here: " + joinQuoted(allowedKeys));
      }
      entries_.emplace_back(key, std::make_pair(keyValue, Value(self.file(), entry.second, childPath(key),
                                                                keyNode.Mark())));
    }
  }

  const Value& self() const { return self_; }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  std::optional<Value> get(const std::string& key) const {
    const Value* value = find(key);
    return value ? std::optional<Value>(*value) : std::nullopt;
  }
  Value require(const std::string& key) const {
    if (const Value* value = find(key)) return *value;
    self_.fail("missing required key '" + key + "'");
  }

 private:
  std::string childPath(const std::string& key) const {
    return self_.path().empty() ? key : self_.path() + "." + key;
  }
  const Value* find(const std::string& key) const {
    for (const auto& [name, pair] : entries_) {
      if (name == key) return &pair.second;
    }
    return nullptr;
  }

  Value self_;
  std::vector<std::pair<std::string, std::pair<Value, Value>>> entries_;  // key → (key, value)
};

Map Value::map(const std::vector<std::string>& allowedKeys, const std::string& context) const {
  return Map(*this, allowedKeys, context);
}

// ---------------------------------------------------------------------------------------------
// 3. Project assets the shot refers to, read once per loadShot.

YAML::Node loadAssetYaml(const fs::path& path) {
  try {
    return YAML::LoadFile(path.string());
  } catch (const YAML::Exception& error) {
    throw InputError({path.string(), error.mark.line + 1, error.mark.column + 1}, "", error.msg);
  }
}

class Assets {
 public:
  explicit Assets(const std::string& projectRoot) : root_(projectRoot.empty() ? "." : projectRoot) {}

  const fs::path& root() const { return root_; }

  // Models are the folders assets/models/NAME holding a model.yaml.
  std::vector<std::string> models() const {
    std::vector<std::string> names;
    std::error_code error;
    for (fs::directory_iterator it(root_ / "assets/models", error), end; !error && it != end; ++it) {
      if (fs::exists(it->path() / "model.yaml")) names.push_back(it->path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  bool hasModel(const std::string& name) const {
    return isIdentifier(name) && fs::exists(root_ / "assets/models" / name / "model.yaml");
  }
  // segments[*].name of assets/models/MODEL/model.yaml (format: docs/models.md).
  const std::vector<std::string>& segments(const std::string& model) {
    auto [it, inserted] = segments_.try_emplace(model);
    if (inserted) {
      const fs::path file = root_ / "assets/models" / model / "model.yaml";
      const YAML::Node doc = loadAssetYaml(file);
      const YAML::Node list = doc.IsMap() ? doc["segments"] : YAML::Node();
      if (!list.IsSequence()) throw InputError({file.string(), 1, 1}, "segments", "expected a list of segments");
      for (const auto& segment : list) {
        if (segment.IsMap() && segment["name"].IsScalar()) it->second.push_back(segment["name"].Scalar());
      }
    }
    return it->second;
  }
  // The keys of `configurations:` in assets/models/configurations.yaml (none if it is absent).
  const std::vector<std::string>& configurations() {
    if (!configurationsRead_) {
      configurationsRead_ = true;
      const fs::path file = root_ / "assets/models/configurations.yaml";
      if (fs::exists(file)) {
        const YAML::Node doc = loadAssetYaml(file);
        const YAML::Node list = doc.IsMap() ? doc["configurations"] : YAML::Node();
        if (!list.IsMap()) throw InputError({file.string(), 1, 1}, "configurations", "expected a mapping of configuration names");
        for (const auto& entry : list) configurations_.push_back(entry.first.Scalar());
      }
    }
    return configurations_;
  }
  // The keys of `poses:` in assets/behaviours/BEHAVIOUR.yaml.
  const std::vector<std::string>& poses(const std::string& behaviour) {
    auto [it, inserted] = poses_.try_emplace(behaviour);
    if (inserted) {
      const fs::path file = root_ / "assets/behaviours" / (behaviour + ".yaml");
      if (!fs::exists(file)) throw InputError({file.string(), 0, 0}, "", "missing: the poses of '" + behaviour + "'");
      const YAML::Node doc = loadAssetYaml(file);
      const YAML::Node poses = doc.IsMap() ? doc["poses"] : YAML::Node();
      if (!poses.IsMap()) throw InputError({file.string(), 1, 1}, "poses", "expected a mapping of pose names");
      for (const auto& pose : poses) it->second.push_back(pose.first.Scalar());
    }
    return it->second;
  }

 private:
  fs::path root_;
  std::map<std::string, std::vector<std::string>> segments_;
  std::map<std::string, std::vector<std::string>> poses_;
  std::vector<std::string> configurations_;
  bool configurationsRead_ = false;
};

// An asset path is relative to the project root and must stay inside assets/ after resolving
// "..", so a shot cannot make a stage read (or hash) anything else on the machine.
std::string checkAssetPath(const Value& value, const Assets& assets) {
  const std::string asset = value.text();
  const fs::path relative(asset);
  if (relative.is_absolute()) value.fail("'" + asset + "' is absolute; give a path relative to the project root, inside assets/");
  const fs::path assetsDir = fs::weakly_canonical(fs::absolute(assets.root() / "assets"));
  const fs::path resolved = fs::weakly_canonical(fs::absolute(assets.root() / relative));
  const fs::path inside = resolved.lexically_relative(assetsDir);
  if (inside.empty() || *inside.begin() == ".." || inside == ".") {
    value.fail("'" + asset + "' is outside assets/; asset paths are relative to the project root "
               "and stay inside assets/ (e.g. assets/props/box.obj)");
  }
  if (!fs::is_regular_file(resolved)) value.fail("'" + asset + "' does not exist under the project root " + assets.root().string());
  return relative.lexically_normal().generic_string();
}

// ---------------------------------------------------------------------------------------------
// 4. The behaviour table. A behaviour's choreography keys take the parameters listed here; the
// sim stage reads them from ChoreographyKey::numbers (SI units, angles in radians) and ::names.
// A new behaviour is one more row.

struct ParameterSpec {
  // kFlag: a cue that is only ever `true` (numbers[name] = 1), such as run's stop.
  enum class Kind { kNumber, kAngle, kName, kFlag };
  std::string name;
  Kind kind = Kind::kNumber;
  Range range;  // kNumber, kAngle: in the YAML's unit (degrees for angles)
  // kName: the allowed words, from the project's assets.
  std::function<std::vector<std::string>(Assets&)> allowedNames;
};

struct BehaviourSpec {
  std::string name;
  std::vector<ParameterSpec> parameters;
};

const std::vector<BehaviourSpec>& behaviourTable() {
  static const std::vector<BehaviourSpec> table = {
      {"stand",
       {{"pose", ParameterSpec::Kind::kName, {},
         [](Assets& assets) { return assets.poses("stand"); }}}},
      // The paper's runner: 2.5–5 m/s (its stated range), facing direction about +Z, and a cue
      // to stop into a stand (checked further in Loader::checkRunKey).
      {"run",
       {{"speed", ParameterSpec::Kind::kNumber,
         Range::between(kRunMinSpeed, kRunMaxSpeed, "m/s").because("the speeds the runner supports"), {}},
        {"heading", ParameterSpec::Kind::kAngle, Range::between(-360, 360, "deg"), {}},
        {"stop", ParameterSpec::Kind::kFlag, {}, {}}}},
  };
  return table;
}

std::vector<std::string> behaviourNames() {
  std::vector<std::string> names;
  for (const auto& behaviour : behaviourTable()) names.push_back(behaviour.name);
  return names;
}

const BehaviourSpec& findBehaviour(const std::string& name) {
  for (const auto& behaviour : behaviourTable()) {
    if (behaviour.name == name) return behaviour;
  }
  throw std::logic_error("findBehaviour: " + name);  // callers check the name first
}

// ---------------------------------------------------------------------------------------------
// 5. The schema.

struct Loader {
  Assets assets;
  Shot shot;

  void readEnvironment(const Value& value) {
    const Map m = value.map({"ground", "props"});
    Environment& env = shot.environment;
    if (auto ground = m.get("ground")) {
      const Map g = ground->map({"stiffness", "dissipation", "static_friction", "dynamic_friction",
                                 "viscous_friction"});
      if (auto v = g.get("stiffness")) env.groundStiffness = v->number(Range::between(1e4, 1e9, "Pa"));
      if (auto v = g.get("dissipation")) env.groundDissipation = v->number(Range::between(0, 10, "s/m"));
      if (auto v = g.get("static_friction")) env.staticFriction = v->number(Range::between(0, 3, ""));
      if (auto v = g.get("dynamic_friction")) env.dynamicFriction = v->number(Range::between(0, 3, ""));
      if (auto v = g.get("viscous_friction")) env.viscousFriction = v->number(Range::atLeast(0, "s/m"));
      if (env.dynamicFriction > env.staticFriction) {
        const Value blame = g.has("dynamic_friction") ? *g.get("dynamic_friction") : *g.get("static_friction");
        blame.fail("dynamic_friction (" + formatNumber(env.dynamicFriction) + ") must not exceed static_friction (" +
                   formatNumber(env.staticFriction) + ")");
      }
    }
    if (auto props = m.get("props")) {
      std::set<std::string> names;
      for (const Value& item : props->items()) {
        const Map p = item.map({"name", "asset", "position", "heading", "scale"});
        Prop prop;
        const Value name = p.require("name");
        prop.name = name.identifier();
        if (!names.insert(prop.name).second) name.fail("duplicate prop name '" + prop.name + "'");
        prop.asset = checkAssetPath(p.require("asset"), assets);
        if (auto v = p.get("position")) prop.position = v->vec3(Range::any("m"));
        if (auto v = p.get("heading")) prop.headingRad = v->angleRad(Range::between(-360, 360, "deg"));
        if (auto v = p.get("scale")) {
          const Range positive = Range::above(0, "");
          if (v->node().IsScalar()) {
            const double s = v->number(positive);
            prop.scale = {s, s, s};
          } else {
            prop.scale = v->vec3(positive);
          }
        }
        env.props.push_back(prop);
      }
    }
  }

  // `actor` is the one being read: its path and the keys before this one.
  ChoreographyKey readKey(const Value& item, const BehaviourSpec& behaviour, const Actor& actor) {
    const bool first = actor.choreography.empty();
    const double previousTime = first ? 0 : actor.choreography.back().time;
    std::vector<std::string> allowed = {"time", "ramp"};
    for (const auto& parameter : behaviour.parameters) allowed.push_back(parameter.name);
    const Map m = item.map(allowed);
    ChoreographyKey key;
    const Value time = m.require("time");
    key.time = time.number(Range::atLeast(0, "s"));
    if (key.time >= shot.duration()) {
      time.fail(formatNumber(key.time) + " s is at or after the end of the shot; allowed: 0 ≤ time < " +
                formatNumber(shot.duration()) + " s (frames " + std::to_string(shot.firstFrame) + "–" +
                std::to_string(shot.lastFrame) + " at " + formatNumber(shot.fps) + " fps)");
    }
    if (!first && key.time <= previousTime) {
      time.fail(formatNumber(key.time) + " s is not after the previous key's " + formatNumber(previousTime) +
                " s; choreography keys are in strictly increasing time");
    }
    if (auto v = m.get("ramp")) key.ramp = v->number(Range::atLeast(0, "s"));
    bool setsSomething = false;
    for (const auto& parameter : behaviour.parameters) {
      const auto v = m.get(parameter.name);
      if (!v) continue;
      setsSomething = true;
      switch (parameter.kind) {
        case ParameterSpec::Kind::kNumber: key.numbers[parameter.name] = v->number(parameter.range); break;
        case ParameterSpec::Kind::kAngle: key.numbers[parameter.name] = v->angleRad(parameter.range); break;
        case ParameterSpec::Kind::kName:
          key.names[parameter.name] = v->choice(parameter.allowedNames(assets), behaviour.name + " " + parameter.name);
          break;
        case ParameterSpec::Kind::kFlag:
          if (!v->boolean()) v->fail("only '" + parameter.name + ": true' is a cue; leave the key out instead of false");
          key.numbers[parameter.name] = 1;
          break;
      }
    }
    if (!setsSomething) {
      std::vector<std::string> names(allowed.begin() + 2, allowed.end());
      m.self().fail("this key sets nothing; a " + behaviour.name + " key sets at least one of " + joinQuoted(names));
    }
    if (behaviour.name == "run") checkRunKey(m, key, actor);
    return key;
  }

  // What the run behaviour cannot do with a key: steer against its path, or do anything after
  // (or while) it stops. The runner stands from its stop to the end of the shot.
  static void checkRunKey(const Map& m, const ChoreographyKey& key, const Actor& actor) {
    if (!actor.choreography.empty() && actor.choreography.back().numbers.count("stop")) {
      m.self().fail("no key may follow a stop (the key at " + formatNumber(actor.choreography.back().time) +
                    " s): the runner stops into a stand and stands to the end of the shot");
    }
    if (actor.path && m.has("heading")) {
      m.get("heading")->fail("this actor has a path, and the path sets the heading; remove the heading key "
                             "(or the path, to steer by heading keys)");
    }
    if (!key.numbers.count("stop")) return;
    for (const std::string other : {"speed", "heading"}) {
      if (m.has(other)) {
        m.get(other)->fail("a stop key sets nothing else: the runner slows down into a stand on its own; "
                           "give '" + other + "' in an earlier key");
      }
    }
    if (m.has("ramp")) {
      m.get("ramp")->fail("a stop key takes no ramp: the runner takes the strides it needs to slow down and stop");
    }
  }

  Actor readActor(const Value& item) {
    // Which keys an actor allows depends on its behaviour: only a runner follows a path.
    std::vector<std::string> keys = {"name", "model", "configuration", "behaviour", "start", "allow_fall",
                                     "choreography"};
    std::string context;
    if (const auto behaviour = item.peek("behaviour"); behaviour && behaviour->node().IsScalar()) {
      const std::string word = behaviour->node().Scalar();
      if (word == "run") keys.insert(keys.end(), {"path", "beyond_limits"});
      const auto names = behaviourNames();
      if (std::find(names.begin(), names.end(), word) != names.end()) context = " for a " + word + " actor";
    }
    const Map m = item.map(keys, context);
    Actor actor;
    const Value name = m.require("name");
    actor.name = name.identifier();
    for (std::size_t i = 0; i < shot.actors.size(); ++i) {
      if (shot.actors[i].name == actor.name) {
        name.fail("duplicate actor name '" + actor.name + "' (also actors[" + std::to_string(i) + "])");
      }
    }
    const Value model = m.require("model");
    actor.model = model.text();
    if (!assets.hasModel(actor.model)) {
      model.fail(unknownChoice("model", actor.model, assets.models()) +
                 " (a model is assets/models/NAME/model.yaml)");
    }
    if (auto v = m.get("configuration")) actor.configuration = v->choice(assets.configurations(), "configuration");
    actor.behaviour = m.require("behaviour").choice(behaviourNames(), "behaviour");
    const bool runs = actor.behaviour == "run";
    std::optional<Value> startPosition, startHeading, startSpeed;
    if (auto start = m.get("start")) {
      const Map s = start->map({"position", "heading", "speed"});
      if ((startPosition = s.get("position"))) {
        const auto p = startPosition->numbers(2, 3, Range::any("m"));
        actor.startPosition = {p[0], p[1], p.size() > 2 ? p[2] : 0.0};
      }
      if ((startHeading = s.get("heading"))) actor.startHeadingRad = startHeading->angleRad(Range::between(-360, 360, "deg"));
      if ((startSpeed = s.get("speed"))) actor.startSpeed = runs ? readRunStartSpeed(*startSpeed) : startSpeed->number(Range::between(0, 5, "m/s"));
    }
    if (auto v = m.get("allow_fall")) actor.allowFall = v->boolean();
    if (auto v = m.get("beyond_limits")) actor.beyondLimits = v->boolean();
    std::vector<Value> pathPoints;  // where each waypoint was written, to blame it
    if (auto v = m.get("path")) actor.path = readRunPath(*v, pathPoints);
    std::vector<Value> keyValues;  // where each choreography key was written, to blame it
    if (auto choreography = m.get("choreography")) {
      keyValues = choreography->items();
      const BehaviourSpec& behaviour = findBehaviour(actor.behaviour);
      for (const Value& key : keyValues) actor.choreography.push_back(readKey(key, behaviour, actor));
      if (runs) checkRunSpeedChanges(actor, keyValues);
    }
    if (runs && actor.path) checkRunPathSpeeds(actor, keyValues, startSpeed);
    if (actor.path) checkRunPath(actor, pathPoints, startPosition, startHeading);
    return actor;
  }

  // 0 (start from a stand) or a speed the runner can already be running at.
  static double readRunStartSpeed(const Value& value) {
    const double speed = value.number(Range::any("m/s"));
    if (speed != 0 && (speed < kRunMinSpeed || speed > kRunMaxSpeed)) {
      value.fail(formatNumber(speed) + " m/s is out of range; allowed: 0 (start from a stand and accelerate) or " +
                 formatNumber(kRunMinSpeed) + "–" + formatNumber(kRunMaxSpeed) +
                 " m/s (already running; the speeds the runner supports)");
    }
    return speed;
  }

  // How the capability errors below end: the escape for a shot that measures the runner there.
  static constexpr const char* kBeyondLimitsHint =
      "; beyond_limits: true on the actor loads it anyway, to measure the runner there (expect falls)";

  // The run's changes of speed against what the runner follows (kRunMaxSpeedChange and
  // kRunMaxChangingSpeed, shot.hpp): each speed key against the speed before it (start.speed;
  // from a stand the first key is the standing start's target, only capped).
  static void checkRunSpeedChanges(const Actor& actor, const std::vector<Value>& keys) {
    if (actor.beyondLimits) return;  // asked for: the shot measures the runner beyond its limits
    double before = actor.startSpeed > 0 ? actor.startSpeed : -1;  // < 0: still standing
    for (std::size_t i = 0; i < actor.choreography.size(); ++i) {
      const auto found = actor.choreography[i].numbers.find("speed");
      if (found == actor.choreography[i].numbers.end()) continue;
      const double speed = found->second;
      const bool fromStand = before < 0;
      // Above kRunMaxChangingSpeed only changes whose other end is kRunFastChangeOtherEnd or below:
      // the fastest speed this key may ask for (other than the one before, a steady run).
      const double fastest = fromStand                             ? kRunMaxChangingSpeed
                             : before > kRunMaxChangingSpeed      ? kRunFastChangeOtherEnd
                             : before <= kRunFastChangeOtherEnd   ? kRunMaxSpeed
                                                                  : kRunMaxChangingSpeed;
      if (speed != before && speed > fastest) {
        keys[i].fail((fromStand ? "from a stand to " + formatNumber(speed) + " m/s"
                                : "a change of speed from " + formatNumber(before) + " to " + formatNumber(speed) + " m/s") +
                     " is more than the runner follows; supported: changes of speed within " + formatNumber(kRunMinSpeed) +
                     "–" + formatNumber(kRunMaxChangingSpeed) + " m/s, and between " + formatNumber(kRunFastChangeOtherEnd) +
                     " m/s or less and up to " + formatNumber(kRunMaxSpeed) + " m/s (faster than " +
                     formatNumber(kRunMaxChangingSpeed) + " m/s otherwise only as a steady run: start.speed and every speed key the same)" +
                     kBeyondLimitsHint);
      }
      if (!fromStand && std::abs(speed - before) > kRunMaxSpeedChange + 1e-9) {
        const double lowest = std::max(kRunMinSpeed, before - kRunMaxSpeedChange);
        const double highest = std::min(fastest, before + kRunMaxSpeedChange);
        keys[i].fail("a change of speed from " + formatNumber(before) + " to " + formatNumber(speed) +
                     " m/s in one key is more than the runner follows; supported: at most " +
                     formatNumber(kRunMaxSpeedChange) + " m/s per key (here " +
                     (highest > lowest ? formatNumber(lowest) + "–" + formatNumber(highest) : formatNumber(lowest)) +
                     " m/s; a larger change as several keys, each reached before the next)" + kBeyondLimitsHint);
      }
      before = speed;
    }
  }

  // A run on a path against the fastest speed the runner follows one (kRunMaxPathSpeed,
  // shot.hpp): start.speed and every speed key, blamed where it is written.
  static void checkRunPathSpeeds(const Actor& actor, const std::vector<Value>& keys, const std::optional<Value>& startSpeed) {
    if (actor.beyondLimits) return;  // asked for: the shot measures the runner beyond its limits
    const auto check = [](const Value& where, double speed) {
      if (speed <= kRunMaxPathSpeed) return;
      where.fail(formatNumber(speed) + " m/s on a path is faster than the runner follows one; supported on a path: " +
                 formatNumber(kRunMinSpeed) + "–" + formatNumber(kRunMaxPathSpeed) + " m/s (up to " +
                 formatNumber(kRunMaxSpeed) + " m/s without a path, steered by start.heading and heading keys)" +
                 kBeyondLimitsHint);
    };
    if (startSpeed) check(*startSpeed, actor.startSpeed);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const auto found = actor.choreography[i].numbers.find("speed");
      if (found != actor.choreography[i].numbers.end()) check(keys[i], found->second);
    }
  }

  // The path block as written; its geometry is checked by checkRunPath once the choreography,
  // and so the speeds the runner must hold on it, are known.
  static RunPath readRunPath(const Value& value, std::vector<Value>& pointValues) {
    const Map m = value.map({"points", "corner_radius", "stop_at_end"});
    RunPath path;
    if (auto v = m.get("corner_radius")) path.cornerRadius = v->number(Range::above(0, "m"));
    if (auto v = m.get("stop_at_end")) path.stopAtEnd = v->boolean();
    const Value points = m.require("points");
    pointValues = points.items();
    if (pointValues.size() < 2) {
      points.fail("a path needs at least 2 points [x, y], got " + std::to_string(pointValues.size()));
    }
    for (std::size_t i = 0; i < pointValues.size(); ++i) {
      const Value& point = pointValues[i];
      const auto xy = point.numbers(2, 3, Range::any("m"));
      PathWaypoint waypoint{xy[0], xy[1], 0};
      const bool end = i == 0 || i + 1 == pointValues.size();
      if (xy.size() == 3) {
        const Value radius = point.items()[2];
        if (end) {
          radius.fail(std::string("the ") + (i == 0 ? "first" : "last") + " point is not a corner, so it has no "
                      "radius; write it [x, y] (a corner point may be [x, y, radius])");
        }
        waypoint.cornerRadius = radius.number(Range::above(0, "m"));
      } else if (!end) {
        waypoint.cornerRadius = path.cornerRadius;  // 0 if not given: a corner then reports it
      }
      path.waypoints.push_back(waypoint);
    }
    return path;
  }

  // The path's corners against geometry (every arc fits between its neighbours) and against
  // the runner (v²/R within kRunMaxLateralAcceleration at the fastest speed the run asks for);
  // then the start, which the path sets: its first point and first direction.
  static void checkRunPath(Actor& actor, const std::vector<Value>& points, const std::optional<Value>& startPosition,
                           const std::optional<Value>& startHeading) {
    const RunPath& path = *actor.path;
    if (const auto problem = findWaypointProblem(path.waypoints)) points[problem->waypoint].fail(describe(*problem, path));
    const GroundPath ground(path.waypoints);
    const auto [speed, speedSource] = fastestRunSpeed(actor);
    for (const GroundPath::Piece& piece : ground.pieces()) {
      if (piece.curvature == 0) continue;
      const double radius = 1 / std::abs(piece.curvature);
      const double lateral = speed * speed / radius;
      if (lateral <= kRunMaxLateralAcceleration || actor.beyondLimits) continue;
      const double minRadius = std::ceil(100 * speed * speed / kRunMaxLateralAcceleration) / 100;
      const double maxSpeed = std::floor(100 * std::sqrt(kRunMaxLateralAcceleration * radius)) / 100;
      const double slowestRadius = std::ceil(100 * kRunMinSpeed * kRunMinSpeed / kRunMaxLateralAcceleration) / 100;
      const std::string slower =
          maxSpeed >= kRunMinSpeed
              ? ", or a run of at most " + formatNumber(maxSpeed) + " m/s for this radius"
              : " (even at the runner's slowest " + formatNumber(kRunMinSpeed) + " m/s a corner needs radius ≥ " +
                    formatNumber(slowestRadius) + " m)";
      points[piece.waypoint].fail(
          "corner radius " + formatNumber(radius) + " m is too tight at " + formatNumber(speed) + " m/s (" +
          speedSource + ", the fastest this run asks for): v²/R = " + formatNumber(lateral) +
          " m/s² is more sideways acceleration than the runner holds (" + formatNumber(kRunMaxLateralAcceleration) +
          " m/s²); supported at " + formatNumber(speed) + " m/s: radius ≥ " + formatNumber(minRadius) + " m" + slower +
          kBeyondLimitsHint);
    }
    const PathWaypoint& first = path.waypoints.front();
    if (startPosition) {
      const double offset = std::hypot(actor.startPosition[0] - first.x, actor.startPosition[1] - first.y);
      if (offset > kRunPathStartTolerance) {
        startPosition->fail("the runner starts " + formatNumber(offset) + " m from its path's first point [" +
                            formatNumber(first.x) + ", " + formatNumber(first.y) + "]; allowed: within " +
                            formatNumber(kRunPathStartTolerance) + " m (or leave start.position out: it is then "
                            "the path's first point)");
      }
    } else {
      actor.startPosition = {first.x, first.y, 0};
    }
    const double pathHeading = ground.at(0).headingRad;
    if (startHeading) {
      const double difference = std::remainder(actor.startHeadingRad - pathHeading, 2 * 3.14159265358979323846);
      if (std::abs(difference) > kStartHeadingToleranceDeg * kRadPerDeg) {
        startHeading->fail("the path sets the heading: the runner starts facing along its first segment, " +
                           formatNumber(pathHeading / kRadPerDeg) + " deg; allowed: within " +
                           formatNumber(kStartHeadingToleranceDeg) + " deg of that, or leave start.heading out");
      }
    }
    actor.startHeadingRad = pathHeading;
  }

  // A start.heading written beside a path only restates the path's first direction; this much
  // disagreement is rounding in a hand-written angle, more is a mistake.
  static constexpr double kStartHeadingToleranceDeg = 5;

  // The fastest desired speed of a run anywhere in the shot, and which part of the shot asks for
  // it. The loader does not predict where on its path the runner is when, so a corner is checked
  // against this speed.
  static std::pair<double, std::string> fastestRunSpeed(const Actor& actor) {
    std::pair<double, std::string> fastest{0, ""};
    const auto consider = [&](double speed, const std::string& source) {
      if (speed > fastest.first) fastest = {speed, source};
    };
    const bool speedSetAtZero = !actor.choreography.empty() && actor.choreography.front().time == 0 &&
                                actor.choreography.front().numbers.count("speed");
    if (actor.startSpeed > 0) {
      consider(actor.startSpeed, "start.speed");
    } else if (!speedSetAtZero) {
      consider(kRunDefaultSpeed, "the default run speed until a key sets one");
    }
    for (std::size_t i = 0; i < actor.choreography.size(); ++i) {
      const auto speed = actor.choreography[i].numbers.find("speed");
      if (speed != actor.choreography[i].numbers.end()) {
        consider(speed->second, "choreography[" + std::to_string(i) + "].speed");
      }
    }
    return fastest;
  }

  static std::string describe(const WaypointProblem& problem, const RunPath& path) {
    const auto point = [&](std::size_t i) {
      return "points[" + std::to_string(i) + "] [" + formatNumber(path.waypoints[i].x) + ", " +
             formatNumber(path.waypoints[i].y) + "]";
    };
    const std::string turn = formatNumber(std::round(problem.turnRad / kRadPerDeg * 10) / 10) + "°";
    const double radius = path.waypoints[problem.waypoint].cornerRadius;
    switch (problem.kind) {
      case WaypointProblem::Kind::kRepeatedPoint:
        return "the same point as " + point(problem.neighbour) + "; consecutive points must differ";
      case WaypointProblem::Kind::kDoublesBack:
        return "the path turns back on itself here (a turn of " + turn +
               "); no arc can round it: make the turn in two corners";
      case WaypointProblem::Kind::kMissingRadius:
        return "the path turns " + turn + " here and the corner has no radius: give the path a corner_radius, or "
               "this point a third number [x, y, radius] (m)";
      case WaypointProblem::Kind::kArcDoesNotFit: {
        std::string message = "the corner's arc (radius " + formatNumber(radius) + " m, turn " + turn + ") needs " +
                              formatNumber(problem.tangentLength) + " m (R·tan(θ/2)) of the segment to " +
                              point(problem.neighbour) + ", which is " + formatNumber(problem.segmentLength) +
                              " m long";
        if (problem.neighbourTangent > 0) {
          message += " and of which the corner at " + point(problem.neighbour) + " needs " +
                     formatNumber(problem.neighbourTangent) + " m";
        }
        const double maxRadius = std::floor(problem.maxRadius * 100) / 100;
        return message + "; supported here: radius ≤ " + formatNumber(maxRadius) + " m";
      }
      case WaypointProblem::Kind::kTooFewPoints:
      case WaypointProblem::Kind::kNotFinite:
        break;  // the reader has already rejected these
    }
    return "not a valid path point";
  }

  const Actor& namedActor(const Value& value) const {
    const std::string name = value.text();
    std::vector<std::string> names;
    for (const auto& actor : shot.actors) {
      if (actor.name == name) return actor;
      names.push_back(actor.name);
    }
    value.fail(unknownChoice("actor", name, names));
  }

  Disturbance readDisturbance(const Value& item) {
    const Map m = item.map({"actor", "body", "start", "duration", "force"});
    Disturbance push;
    const Actor& actor = namedActor(m.require("actor"));
    push.actor = actor.name;
    push.body = m.require("body").choice(assets.segments(actor.model), actor.model + " segment");
    const Value start = m.require("start");
    push.start = start.number(Range::atLeast(0, "s"));
    if (push.start >= shot.duration()) {
      start.fail(formatNumber(push.start) + " s is at or after the end of the shot (" + formatNumber(shot.duration()) +
                 " s); allowed: 0 ≤ start < " + formatNumber(shot.duration()) + " s");
    }
    push.duration = m.require("duration").number(Range{0, 5, "s", true, {}});
    const Value force = m.require("force");
    push.force = force.vec3(Range::any("N"));
    const double magnitude = std::hypot(push.force[0], push.force[1], push.force[2]);
    if (magnitude > 2000) force.fail("|force| = " + formatNumber(magnitude) + " N is out of range; allowed: ≤ 2000 N");
    return push;
  }

  void readSim(const Value& value) {
    const Map m = value.map({"sample_rate", "accuracy", "newton_convergence"});
    if (auto v = m.get("sample_rate")) shot.sim.sampleRate = v->number(Range::between(60, 2000, "Hz"));
    if (auto v = m.get("accuracy")) shot.sim.accuracy = v->number(Range::between(1e-6, 1e-1, ""));
    if (auto v = m.get("newton_convergence")) shot.sim.newtonConvergence = v->number(Range::between(1e-3, 1, ""));
  }

  // Some keys apply to every camera, others to one type only.
  void readCamera(const Value& value) {
    Camera& camera = shot.camera;
    if (auto type = value.peek("type")) camera.type = type->choice({"look_at", "tracking", "dolly"}, "camera type");
    std::vector<std::string> keys = {"type", "fov", "aperture", "focus_distance"};
    if (camera.type == "look_at") keys.insert(keys.end(), {"position", "target"});
    if (camera.type == "tracking") keys.insert(keys.end(), {"actor", "offset", "smoothing"});
    if (camera.type == "dolly") keys.insert(keys.end(), {"path", "target"});
    const Map m = value.map(keys, " for a " + camera.type + " camera");
    if (auto v = m.get("position")) camera.position = v->vec3(Range::any("m"));
    if (auto v = m.get("target")) camera.target = v->vec3(Range::any("m"));
    if (camera.type == "tracking") camera.actor = namedActor(m.require("actor")).name;
    if (auto v = m.get("offset")) camera.offset = v->vec3(Range::any("m"));
    if (auto v = m.get("smoothing")) camera.smoothing = v->number(Range::between(0, 10, "s"));
    if (camera.type == "dolly") {
      const Value path = m.require("path");
      for (const Value& point : path.items()) camera.path.push_back(point.vec3(Range::any("m")));
      if (camera.path.size() < 2) path.fail("a dolly path needs at least 2 points, got " + std::to_string(camera.path.size()));
    }
    if (auto v = m.get("fov")) camera.fovDeg = v->number(Range::between(1, 170, "deg"));
    if (auto v = m.get("aperture")) camera.aperture = v->number(Range::atLeast(0, "m"));
    if (auto v = m.get("focus_distance")) camera.focusDistance = v->number(Range::atLeast(0, "m"));
  }

  Light readLight(const Value& item) {
    Light light;
    if (auto type = item.peek("type")) light.type = type->choice({"sun", "sky", "area", "point"}, "light type");
    std::vector<std::string> keys = {"type", "color", "intensity"};
    if (light.type == "sun") keys.insert(keys.end(), {"direction", "angle"});
    if (light.type == "area") keys.insert(keys.end(), {"position", "direction", "size"});
    if (light.type == "point") keys.insert(keys.end(), {"position"});
    const Map m = item.map(keys, " for a " + light.type + " light");
    if (auto v = m.get("direction")) light.direction = v->direction();
    if (auto v = m.get("position")) light.position = v->vec3(Range::any("m"));
    if (auto v = m.get("color")) light.color = v->vec3(Range::atLeast(0, ""));
    if (auto v = m.get("intensity")) light.intensity = v->number(Range::atLeast(0, ""));
    if (auto v = m.get("angle")) light.angleDeg = v->number(Range::between(0, 45, "deg"));
    if (auto v = m.get("size")) light.size = v->number(Range::above(0, "m"));
    return light;
  }

  void readRender(const Value& value) {
    const Map m = value.map({"resolution", "samples", "max_bounces", "shutter"});
    RenderSettings& render = shot.render;
    if (auto v = m.get("resolution")) {
      const auto items = v->items();
      if (items.size() != 2) v->fail("expected [width, height] in pixels, got " + std::to_string(items.size()) + " values");
      render.width = items[0].integer(Range::between(1, 8192, "px"));
      render.height = items[1].integer(Range::between(1, 8192, "px"));
    }
    if (auto v = m.get("samples")) render.samplesPerPixel = v->integer(Range::between(1, 4096, "samples per pixel"));
    if (auto v = m.get("max_bounces")) render.maxBounces = v->integer(Range::between(0, 16, ""));
    if (auto v = m.get("shutter")) render.shutter = v->number(Range::between(0, 1, "frames"));
  }

  void readShot(const Value& top) {
    const Map m = top.map({"shot", "frames", "fps", "environment", "actors", "disturbances", "sim", "camera",
                           "lights", "render"});
    shot.name = m.require("shot").identifier();
    const Value frames = m.require("frames");
    const auto range = frames.items();
    if (range.size() != 2) frames.fail("expected [first, last], got " + std::to_string(range.size()) + " values");
    shot.firstFrame = range[0].integer(Range::between(0, 1e6, ""));
    shot.lastFrame = range[1].integer(Range::between(shot.firstFrame, 1e6, ""));
    shot.fps = m.require("fps").number(Range::between(1, 240, "fps"));
    if (auto v = m.get("environment")) readEnvironment(*v);
    const Value actors = m.require("actors");
    for (const Value& item : actors.items()) shot.actors.push_back(readActor(item));
    if (shot.actors.empty()) actors.fail("a shot needs at least one actor");
    if (auto v = m.get("disturbances")) {
      for (const Value& item : v->items()) shot.disturbances.push_back(readDisturbance(item));
    }
    if (auto v = m.get("sim")) readSim(*v);
    if (auto v = m.get("camera")) readCamera(*v);
    if (auto v = m.get("lights")) {
      for (const Value& item : v->items()) shot.lights.push_back(readLight(item));
    }
    if (auto v = m.get("render")) readRender(*v);
  }
};

// ---------------------------------------------------------------------------------------------
// 6. Canonical text for the sim hash.

std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string exact(const Vec3& v) { return exact(v[0]) + " " + exact(v[1]) + " " + exact(v[2]); }

}  // namespace

Shot loadShot(const std::string& path, const std::string& projectRoot) {
  const std::string text = readShotText(path);
  YAML::Node document;
  try {
    document = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError({path, error.mark.line + 1, error.mark.column + 1}, "", "YAML syntax error: " + error.msg);
  }
  if (!document.IsDefined() || document.IsNull()) {
    throw InputError({path, 0, 0}, "", "the file is empty; a shot needs at least 'shot', 'frames', 'fps' and 'actors'");
  }
  Loader loader{Assets(projectRoot), Shot()};
  loader.shot.file = path;
  loader.readShot(Value(path, document, "", document.Mark()));
  return loader.shot;
}

std::string simInputsCanonical(const Shot& shot) {
  std::ostringstream out;
  out << "shot " << quoted(shot.name) << "\n";
  out << "frames " << shot.firstFrame << " " << shot.lastFrame << "\n";
  out << "fps " << exact(shot.fps) << "\n";
  const Environment& env = shot.environment;
  out << "ground " << exact(env.groundStiffness) << " " << exact(env.groundDissipation) << " "
      << exact(env.staticFriction) << " " << exact(env.dynamicFriction) << " " << exact(env.viscousFriction) << "\n";
  for (const Prop& prop : env.props) {
    out << "prop " << quoted(prop.name) << " " << quoted(prop.asset) << " position " << exact(prop.position)
        << " heading " << exact(prop.headingRad) << " scale " << exact(prop.scale) << "\n";
  }
  for (const Actor& actor : shot.actors) {
    out << "actor " << quoted(actor.name) << " model " << quoted(actor.model) << " behaviour "
        << quoted(actor.behaviour) << " start " << exact(actor.startPosition) << " heading "
        << exact(actor.startHeadingRad) << " allow_fall " << (actor.allowFall ? 1 : 0);
    if (actor.startSpeed != 0) out << " speed " << exact(actor.startSpeed);  // absent: old hashes unchanged
    if (!actor.configuration.empty()) out << " configuration " << quoted(actor.configuration);
    out << "\n";
    if (actor.path) {
      out << "  path corner_radius " << exact(actor.path->cornerRadius) << " stop_at_end "
          << (actor.path->stopAtEnd ? 1 : 0) << "\n";
      for (const PathWaypoint& point : actor.path->waypoints) {
        out << "    point " << exact(point.x) << " " << exact(point.y) << " " << exact(point.cornerRadius) << "\n";
      }
    }
    for (const ChoreographyKey& key : actor.choreography) {
      out << "  key " << exact(key.time) << " ramp " << exact(key.ramp);
      for (const auto& [name, value] : key.numbers) out << " " << name << " " << exact(value);  // std::map: sorted
      for (const auto& [name, value] : key.names) out << " " << name << " " << quoted(value);
      out << "\n";
    }
  }
  for (const Disturbance& push : shot.disturbances) {
    out << "disturbance " << quoted(push.actor) << " " << quoted(push.body) << " start " << exact(push.start)
        << " duration " << exact(push.duration) << " force " << exact(push.force) << "\n";
  }
  out << "sim " << exact(shot.sim.sampleRate) << " " << exact(shot.sim.accuracy) << " newton "
      << exact(shot.sim.newtonConvergence) << "\n";
  return out.str();
}

}  // namespace athletics
