// A scene file's bindings (docs/scenes.md): how the model is played and heard. [[voice]],
// [[map]] (a model attribute to a voice parameter), [[note]] (MIDI notes to exciters, with
// their hammers), [[cc]] (MIDI controllers to link groups or a tonic), [[listen]] (mics) and
// [[gesture]] (a timed score), read in that order after the structure.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <utility>

#include "engine/limits.h"
#include "instruments/scene/scene_load_context.h"

namespace msd::scene_load {

namespace {

namespace fs = std::filesystem;

class BindingsReader {
 public:
  explicit BindingsReader(LoadContext& c) : c_(c) {}

  void Read() {
    ForEachTable(c_.root, file_, "voice",
                 [&](const TomlFields& f, const toml::table&) { ReadVoice(f); });
    ForEachTable(c_.root, file_, "map",
                 [&](const TomlFields& f, const toml::table&) { ReadMapping(f); });
    ForEachTable(c_.root, file_, "note",
                 [&](const TomlFields& f, const toml::table&) { ReadNote(f); });
    ForEachTable(c_.root, file_, "cc", [&](const TomlFields& f, const toml::table&) { ReadCc(f); });
    ForEachTable(c_.root, file_, "listen",
                 [&](const TomlFields& f, const toml::table&) { ReadListen(f); });
    ForEachTable(c_.root, file_, "gesture",
                 [&](const TomlFields& f, const toml::table&) { ReadGesture(f); });
  }

 private:
  void ReadVoice(const TomlFields& f) {
    f.Only({"type", "name", "gain", "frequencies", "pans", "source", "heads", "grain_ms", "density",
            "pitch", "jitter", "tonic", "polyphony", "attack", "decay", "sustain", "release",
            "notes", "glide_ms"});
    VoiceDef v;
    const std::string type = f.String("type");
    v.name = f.String("name", type);
    v.gain = static_cast<float>(f.Number("gain", 1.0, 0.0, 100.0));
    v.glideSeconds = static_cast<float>(f.Number("glide_ms", 0.0, 0.0, 10000.0) / 1000.0);
    if (type == "additive") {
      v.kind = VoiceKind::kAdditive;
      for (double hz : f.Numbers("frequencies")) {
        if (!(hz > 0 && hz < 20000)) f.Fail("frequencies", "each must be from 0 to 20000 Hz");
        v.frequencies.push_back(static_cast<float>(hz));
      }
      if (v.frequencies.empty()) f.Fail("frequencies", "an additive voice needs partials");
      for (double p : f.Numbers("pans"))
        v.pans.push_back(static_cast<float>(std::clamp(p, -1.0, 1.0)));
      if (!v.pans.empty() && v.pans.size() != v.frequencies.size())
        f.Fail("pans", "needs one pan per frequency");
    } else if (type == "granular") {
      v.kind = VoiceKind::kGranular;
      v.source = Relative(file_, f.String("source"));
      if (!fs::exists(v.source))
        f.Fail("source", "\'" + EchoToken(v.source) + "\': no such sound file");
      v.heads = static_cast<int>(f.Integer("heads", 8, 1, 64));
      v.grainSeconds = static_cast<float>(f.Number("grain_ms", 80, 1, 2000) / 1000.0);
      v.density = static_cast<float>(f.Number("density", 40, 0.1, 2000));
      v.pitch = static_cast<float>(f.Number("pitch", 1, 0.0625, 16));
      v.positionJitter = static_cast<float>(f.Number("jitter", 0, 0, 1));
    } else if (type == "scale") {
      v.kind = VoiceKind::kScale;
      v.tonic = static_cast<float>(f.Number("tonic", 60, 0, 127));
    } else if (type == "sine") {
      v.kind = VoiceKind::kSine;
      v.polyphony = static_cast<int>(f.Integer("polyphony", 16, 1, 256));
      v.attack = static_cast<float>(f.Number("attack", 0.005, 0, 10));
      v.decay = static_cast<float>(f.Number("decay", 0.1, 0, 10));
      v.sustain = static_cast<float>(f.Number("sustain", 0.7, 0, 1));
      v.release = static_cast<float>(f.Number("release", 0.3, 0, 30));
      v.playsNotes = f.Bool("notes", true);
    } else {
      f.Fail("type", "\'" + EchoToken(type) + "\' is not additive, granular, scale or sine");
    }
    def_.voices.push_back(std::move(v));
  }

  int VoiceIndex(const TomlFields& f, const std::string& key) const {
    const toml::node* n = f.Node(key);
    if (!n) {
      if (def_.voices.size() == 1) return 0;
      f.Fail(key, "is required when the scene has several voices");
    }
    const std::string name = f.String(key);
    for (size_t i = 0; i < def_.voices.size(); ++i)
      if (def_.voices[i].name == name) return static_cast<int>(i);
    f.Fail(key, "no voice is named '" + name + "'");
  }

  // [[map]]: a model attribute (from) of a mass, a link or the whole model, to a voice
  // parameter (to); mass, axis and index may be lists, one mapping per entry.
  void ReadMapping(const TomlFields& f) {
    f.Only({"from", "mass", "link", "axis", "abs", "in", "curve", "out", "to", "voice", "index"});
    MappingDef m;
    m.line = f.Line();
    m.source = MappingSource(f);
    m.target = MappingTarget(f);
    m.voice = VoiceIndex(f, "voice");
    const VoiceDef& v = def_.voices[m.voice];
    CheckMappingTarget(f, m.target, v);
    const std::vector<int> axes = MappingAxes(f);
    m.absolute = f.Bool("abs", false);
    ReadMappingRanges(f, m);
    std::vector<int> masses{-1};
    const bool massSource = m.source == SourceKind::kPosition || m.source == SourceKind::kSpeed ||
                            m.source == SourceKind::kForce;
    if (massSource) masses = masses_.Resolve(f, "mass");
    AddMappings(f, m, axes, masses, VoiceCapacity(v));
  }

  static SourceKind MappingSource(const TomlFields& f) {
    static const std::map<std::string, SourceKind> kSources = {
        {"position", SourceKind::kPosition},
        {"speed", SourceKind::kSpeed},
        {"force", SourceKind::kForce},
        {"length", SourceKind::kLength},
        {"mean_position", SourceKind::kMeanPosition},
        {"std_position", SourceKind::kStdPosition},
        {"mean_speed", SourceKind::kMeanSpeed},
        {"std_speed", SourceKind::kStdSpeed},
        {"mean_force", SourceKind::kMeanForce},
        {"std_force", SourceKind::kStdForce},
        {"mean_length", SourceKind::kMeanLength},
        {"std_length", SourceKind::kStdLength}};
    const std::string from = f.String("from");
    auto s = kSources.find(from);
    if (s == kSources.end()) f.Fail("from", "\'" + EchoToken(from) + "\' is not a model attribute");
    return s->second;
  }

  static TargetKind MappingTarget(const TomlFields& f) {
    static const std::map<std::string, TargetKind> kTargets = {
        {"amplitude", TargetKind::kPartialAmplitude},
        {"frequency", TargetKind::kPartialFrequency},
        {"head_position", TargetKind::kHeadPosition},
        {"head_gain", TargetKind::kHeadGain},
        {"scale_amplitude", TargetKind::kScaleAmplitude}};
    const std::string to = f.String("to");
    auto t = kTargets.find(to);
    if (t == kTargets.end()) f.Fail("to", "\'" + EchoToken(to) + "\' is not a voice parameter");
    return t->second;
  }

  // A target belongs to one kind of voice: partials to additive, heads to granular.
  static void CheckMappingTarget(const TomlFields& f, TargetKind target, const VoiceDef& v) {
    const bool wantsAdditive =
        target == TargetKind::kPartialAmplitude || target == TargetKind::kPartialFrequency;
    const bool wantsGranular =
        target == TargetKind::kHeadPosition || target == TargetKind::kHeadGain;
    if ((wantsAdditive && v.kind != VoiceKind::kAdditive) ||
        (wantsGranular && v.kind != VoiceKind::kGranular) ||
        (target == TargetKind::kScaleAmplitude && v.kind != VoiceKind::kScale))
      f.Fail("to",
             "\'" + EchoToken(f.String("to")) + "\' is not a parameter of voice '" + v.name + "'");
  }

  // axis may be an array too (1-based numbers), paired like index.
  std::vector<int> MappingAxes(const TomlFields& f) const {
    std::vector<int> axes;
    if (!f.Has("axis") || !f.Node("axis")->is_array()) {
      axes.push_back(Axis(f, "axis", def_.dims, 0));
      return axes;
    }
    for (double a : f.Numbers("axis")) {
      if (a != std::floor(a) || a < 1 || a > def_.dims)
        f.Fail("axis", "must hold axis numbers from 1 to " + std::to_string(def_.dims));
      axes.push_back(static_cast<int>(a) - 1);
    }
    return axes;
  }

  // in = [min, max] of the attribute to out = [min, max] of the parameter, along curve.
  static void ReadMappingRanges(const TomlFields& f, MappingDef& m) {
    const std::vector<double> in = f.Has("in") ? f.Numbers("in") : std::vector<double>{0, 1};
    const std::vector<double> out = f.Has("out") ? f.Numbers("out") : std::vector<double>{0, 1};
    if (in.size() != 2 || !(in[0] != in[1])) f.Fail("in", "must be [min, max] with min != max");
    if (out.size() != 2) f.Fail("out", "must be [min, max]");
    m.inMin = in[0], m.inMax = in[1], m.outMin = out[0], m.outMax = out[1];
    m.curve = f.Number("curve", 1.0, 0.01, 100.0);
  }

  // The parameters of a voice a mapping's index may name: partials, heads or degrees.
  static int VoiceCapacity(const VoiceDef& v) {
    return v.kind == VoiceKind::kAdditive   ? static_cast<int>(v.frequencies.size())
           : v.kind == VoiceKind::kGranular ? v.heads
           : v.kind == VoiceKind::kScale    ? 13
                                            : 0;
  }

  // One mapping per entry of the mass, axis and index lists (each of length n, or one value).
  void AddMappings(const TomlFields& f, const MappingDef& m, const std::vector<int>& axes,
                   const std::vector<int>& masses, int capacity) {
    std::vector<double> indices = f.Has("index") ? f.Numbers("index") : std::vector<double>{0};
    const size_t n = std::max({indices.size(), masses.size(), axes.size()});
    if ((indices.size() != n && indices.size() != 1) ||
        (masses.size() != n && masses.size() != 1) || (axes.size() != n && axes.size() != 1))
      f.Fail("index", "mass, axis and index lists must have the same length (or one value)");
    for (size_t i = 0; i < n; ++i) {
      MappingDef e = m;
      e.axis = axes[axes.size() == 1 ? 0 : i];
      e.mass = masses[masses.size() == 1 ? 0 : i];
      const double idx = indices[indices.size() == 1 ? 0 : i];
      if (idx != std::floor(idx) || idx < 0 || idx >= capacity)
        f.Fail("index", "must be a whole number from 0 to " + std::to_string(capacity - 1));
      e.index = static_cast<int>(idx);
      if (m.source == SourceKind::kLength) {
        e.link = static_cast<int>(
            f.Integer("link", 0, 0, static_cast<long long>(def_.links.size()) + 1000000));
      }
      def_.mappings.push_back(e);
    }
  }

  void ReadNote(const TomlFields& f) {
    f.Only({"low", "high", "mass", "axis", "force", "type", "hammer_mass", "stiffness", "speed",
            "contact", "amount", "retune", "release_s", "hold"});
    NoteBinding b;
    const std::string type = f.String("type", "force");
    if (type == "force")
      b.type = ExciterKind::kForce;
    else if (type == "strike")
      b.type = ExciterKind::kStrike;
    else if (type == "pluck")
      b.type = ExciterKind::kPluck;
    else
      f.Fail("type", "\'" + EchoToken(type) + "\' is not force, strike or pluck");
    auto onlyFor = [&](ExciterKind kind, std::initializer_list<const char*> keys, const char* t) {
      for (const char* k : keys)
        if (b.type != kind && f.Has(k)) f.Fail(k, std::string("belongs to type = \"") + t + "\"");
    };
    onlyFor(ExciterKind::kStrike, {"hammer_mass", "stiffness", "speed", "contact"}, "strike");
    onlyFor(ExciterKind::kPluck, {"amount"}, "pluck");
    if (b.type != ExciterKind::kForce && f.Has("force"))
      f.Fail("force", "belongs to type = \"force\"");
    b.line = f.Line();
    b.low = static_cast<int>(f.Integer("low", 0, 0, 127));
    b.high = static_cast<int>(f.Integer("high", 127, b.low, 127));
    b.masses = masses_.Resolve(f, "mass");
    const toml::node* ax = f.Node("axis");
    if (ax && ax->is_string() && ax->value<std::string>().value() == "note") {
      b.axisFromNote = true;
      if (b.high - b.low >= def_.dims)
        f.Fail("axis", "'note' needs high - low < dims (" + std::to_string(def_.dims) + ")");
    } else {
      b.axis = Axis(f, "axis", def_.dims, 0);
    }
    b.force = f.Number("force", 1.0);
    if (b.type != ExciterKind::kForce && b.axisFromNote)
      f.Fail("axis", "'note' needs type = \"force\"");
    if (b.type == ExciterKind::kPluck) b.amount = f.Number("amount", 0.1, -1e6, 1e6);
    if (b.type == ExciterKind::kStrike) AddHammers(f, b);
    b.retune = f.Bool("retune", true);
    b.releaseTicks = f.Number("release_s", 0.5, 1e-3, 1e3) * def_.clock.hz;
    b.hold = f.Bool("hold", false);
    if (b.hold && b.type != ExciterKind::kForce) f.Fail("hold", "belongs to type = \"force\"");
    if (b.hold && def_.polyphony == 0)
      f.Fail("hold", "needs [scene] polyphony (a held force drives the note's copy)");
    def_.notes.push_back(std::move(b));
  }

  // A hammer per target: a mass `hammer_mass` resting beyond the contact distance on the
  // negative side of `axis`, and a contact link to the target whose rest length equals its
  // Lmax (eq. 4.18), so it pushes while closer than `contact` and never pulls. `speed` is in
  // model units per second at velocity 127, per tick here.
  void AddHammers(const TomlFields& f, NoteBinding& b) {
    const double hammerMass = f.Number("hammer_mass", 1.0, 1e-12, 1e12);
    const double k = f.Number("stiffness", 0.1, 0.0, 1e12);
    b.hammerSpeed = f.Number("speed", 100.0, 0.0, 1e9) / def_.clock.hz;
    b.contact = f.Number("contact", 1.0, 1e-9, 1e9);
    c_.CheckRoom(f, "mass", static_cast<long long>(b.masses.size()),
                 static_cast<long long>(b.masses.size()));
    for (int target : b.masses) {
      const Model<double>& mirror = masses_.Mirror();
      const int t = mirror.Directory().MassIndexOfId(target);
      MassDef h;
      h.name = "hammer";
      h.mass = hammerMass;
      h.position.assign(mirror.Masses().Position(t), mirror.Masses().Position(t) + def_.dims);
      h.position[b.axis] -= 2.0 * b.contact;  // at rest, out of contact
      masses_.Add(f, "mass", h);
      const int id = mirror.Masses().Id(mirror.MassCount() - 1);
      LinkDef l;
      l.name = "hammer_contact";
      l.mass1 = id;
      l.mass2 = target;
      l.stiffness = k;
      l.hasRestLength = true;
      l.restLength = b.contact;
      l.maxLength = b.contact;
      def_.hammerMasses.push_back(std::move(h));
      def_.hammerLinks.push_back(std::move(l));
      b.hammers.push_back(id);
    }
  }

  void ReadListen(const TomlFields& f) {
    f.Only({"mass", "axis", "what", "gain", "channel", "dc_block"});
    ListenDef l;
    l.line = f.Line();
    l.mass = masses_.ResolveOne(f, "mass");
    l.axis = Axis(f, "axis", def_.dims, 0);
    const std::string what = f.String("what", "position");
    if (what == "position")
      l.what = ListenWhat::kPosition;
    else if (what == "speed")
      l.what = ListenWhat::kSpeed;
    else if (what == "force")
      l.what = ListenWhat::kForce;
    else
      f.Fail("what", "\'" + EchoToken(what) + "\' is not position, speed or force");
    l.gain = f.Number("gain", 1.0, -1e12, 1e12);
    l.channel = static_cast<int>(f.Integer("channel", -1, 0, def_.channels - 1));
    if (f.Has("dc_block"))
      l.dcBlockHz = f.Number("dc_block", 0.0, 1e-3, std::min(20000.0, def_.clock.hz / 4));
    def_.listens.push_back(l);
  }

  void ReadCc(const TomlFields& f) {
    f.Only({"cc", "param", "links", "voice", "out"});
    CcBinding b;
    b.line = f.Line();
    const toml::node* ccNode = f.Node("cc");
    if (ccNode && ccNode->is_string()) {
      const std::string which = f.String("cc");
      if (which == "bend")
        b.cc = kPitchBendCc;
      else if (which == "aftertouch")
        b.cc = kAftertouchCc;
      else
        f.Fail("cc", "\'" + EchoToken(which) + "\' is not a CC number, \"bend\" or \"aftertouch\"");
    } else {
      b.cc = static_cast<int>(f.Integer("cc", 1, 0, 127));
    }
    const std::string p = f.String("param");
    if (p == "K")
      b.param = CcParam::kStiffness;
    else if (p == "D")
      b.param = CcParam::kDamping;
    else if (p == "L0")
      b.param = CcParam::kRestLength;
    else if (p == "tonic")
      b.param = CcParam::kTonic;
    else
      f.Fail("param", "\'" + EchoToken(p) + "\' is not K, D, L0 or tonic");
    const std::vector<double> out = f.Numbers("out");
    if (out.size() != 2) f.Fail("out", "must be [min, max]");
    b.outMin = out[0], b.outMax = out[1];
    if (b.param == CcParam::kTonic) {
      b.voice = VoiceIndex(f, "voice");
      if (def_.voices[b.voice].kind != VoiceKind::kScale) f.Fail("voice", "must be a scale voice");
    } else {
      const std::string group = f.String("links");
      for (size_t i = 0; i < def_.links.size(); ++i)
        if (def_.links[i].name == group) b.links.push_back(static_cast<int>(i));
      if (b.links.empty()) f.Fail("links", "no link is named '" + group + "'");
    }
    def_.ccs.push_back(std::move(b));
  }

  void ReadGesture(const TomlFields& f) {
    f.Only({"at", "type", "mass", "to", "duration", "axis", "value", "cc", "note", "velocity"});
    GestureDef g;
    g.line = f.Line();
    const double at = f.Number("at", 0.0, 0.0, 1e6);
    g.tick = static_cast<std::int64_t>(std::llround(at * def_.clock.hz));
    const std::string type = f.String("type");
    if (type == "grab") {
      g.kind = GestureDef::Kind::kGrab;
      g.mass = masses_.ResolveOne(f, "mass");
      g.to = Vector(f, "to", def_.dims);
      g.durationTicks = std::max<std::int64_t>(
          1, std::llround(f.Number("duration", 0.1, 0.0, 1e6) * def_.clock.hz));
    } else if (type == "force") {
      g.kind = GestureDef::Kind::kForce;
      g.mass = masses_.ResolveOne(f, "mass");
      g.axis = Axis(f, "axis", def_.dims, 0);
      g.value = f.Number("value");
    } else if (type == "cc") {
      g.kind = GestureDef::Kind::kControlChange;
      g.number = static_cast<int>(f.Integer("cc", 1, 0, 127));
      g.value = f.Number("value", 0, 0, 127);
    } else if (type == "note") {
      g.kind = GestureDef::Kind::kNote;
      g.number = static_cast<int>(f.Integer("note", 60, 0, 127));
      g.value = f.Number("velocity", 100, 0, 127);
    } else {
      f.Fail("type", "\'" + EchoToken(type) + "\' is not grab, force, cc or note");
    }
    def_.gestures.push_back(std::move(g));
  }

  LoadContext& c_;
  const std::string& file_ = c_.file;
  SceneDef& def_ = c_.def;
  MassTable& masses_ = c_.masses;
};

}  // namespace

void ReadBindings(LoadContext& c) {
  BindingsReader(c).Read();
}

}  // namespace msd::scene_load
