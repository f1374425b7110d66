// A polyphonic scene's expression (docs/mpe.md): [[expression]] (a note's bend, pressure,
// slide or release velocity to a parameter of its copy) and [mpe] (the zone), read after the
// bindings, whose [[note]] and [[listen]] tables they may name.
#include <cmath>
#include <string>
#include <utility>

#include "engine/limits.h"
#include "instruments/scene/scene_load_context.h"

namespace msd::scene_load {

namespace {

class ExpressionReader {
 public:
  explicit ExpressionReader(LoadContext& c) : c_(c) {}

  void Read() {
    ForEachTable(c_.root, file_, "expression",
                 [&](const TomlFields& f, const toml::table&) { ReadExpression(f); });
    ReadMpe();
  }

 private:
  // [[expression]] (docs/mpe.md): after [[note]] and [[listen]], which it may name.
  void ReadExpression(const TomlFields& f) {
    f.Only({"source", "param", "links", "mic", "out", "curve"});
    if (def_.polyphony == 0)
      f.Fail("source", "[[expression]] needs [scene] polyphony (it drives a note's copy)");
    if (static_cast<int>(def_.expressions.size()) >= kMaxExpressions)
      f.Fail("source", "at most " + std::to_string(kMaxExpressions) + " [[expression]] tables");
    ExpressionDef e;
    e.line = f.Line();
    const std::string source = f.String("source");
    if (source == "bend")
      e.source = ExpressionSource::kBend;
    else if (source == "pressure")
      e.source = ExpressionSource::kPressure;
    else if (source == "slide")
      e.source = ExpressionSource::kSlide;
    else if (source == "release_velocity")
      e.source = ExpressionSource::kReleaseVelocity;
    else
      f.Fail("source", "\'" + EchoToken(source) +
                           "\' is not bend, pressure, slide (CC 74) or release_velocity");
    const std::string p = f.String("param");
    static constexpr std::pair<const char*, ExpressionParam> kParams[] = {
        {"pitch", ExpressionParam::kPitch}, {"K", ExpressionParam::kStiffness},
        {"D", ExpressionParam::kDamping},   {"L0", ExpressionParam::kRestLength},
        {"force", ExpressionParam::kForce}, {"amount", ExpressionParam::kAmount},
        {"speed", ExpressionParam::kSpeed}, {"gain", ExpressionParam::kGain}};
    bool known = false;
    for (const auto& [name, param] : kParams)
      if (p == name) e.param = param, known = true;
    if (!known)
      f.Fail("param",
             "\'" + EchoToken(p) + "\' is not pitch, K, D, L0, force, amount, speed or gain");
    ReadExpressionTarget(f, e);
    ReadExpressionOut(f, e);
    def_.expressions.push_back(std::move(e));
  }

  // What an [[expression]]'s param names: links, a mic, or a [[note]] of the exciter's type.
  void ReadExpressionTarget(const TomlFields& f, ExpressionDef& e) {
    const bool onLinks = e.param == ExpressionParam::kStiffness ||
                         e.param == ExpressionParam::kDamping ||
                         e.param == ExpressionParam::kRestLength;
    if (onLinks) {
      const std::string group = f.String("links");
      for (size_t i = 0; i < def_.links.size(); ++i)
        if (def_.links[i].name == group) e.links.push_back(static_cast<int>(i));
      if (e.links.empty()) f.Fail("links", "no link is named \'" + EchoToken(group) + "\'");
    } else if (f.Has("links")) {
      f.Fail("links", "belongs to param = K, D or L0");
    }
    if (e.param == ExpressionParam::kGain) {
      if (def_.listens.empty()) f.Fail("param", "gain needs a [[listen]]");
      if (f.Has("mic"))
        e.mic = static_cast<int>(
            f.Integer("mic", 0, 0, static_cast<long long>(def_.listens.size()) - 1));
    } else if (f.Has("mic")) {
      f.Fail("mic", "belongs to param = gain");
    }
    const auto needs = [&](ExciterKind kind, const char* type) {
      for (const NoteBinding& b : def_.notes)
        if (b.type == kind) return;
      f.Fail("param", std::string("no [[note]] has type = \"") + type + "\"");
    };
    if (e.param == ExpressionParam::kForce) needs(ExciterKind::kForce, "force");
    if (e.param == ExpressionParam::kAmount) needs(ExciterKind::kPluck, "pluck");
    if (e.param == ExpressionParam::kSpeed) needs(ExciterKind::kStrike, "strike");
  }

  void ReadExpressionOut(const TomlFields& f, ExpressionDef& e) {
    const std::string curve = f.String("curve", "linear");
    if (curve != "linear" && curve != "exp")
      f.Fail("curve", "\'" + EchoToken(curve) + "\' is not linear or exp");
    e.exponential = curve == "exp";
    if (!f.Has("out")) {
      if (e.param != ExpressionParam::kPitch || e.source != ExpressionSource::kBend)
        f.Fail("out", "must be [min, max] (only a bend on pitch may leave it: its bend range)");
      if (e.exponential) f.Fail("curve", "a bend on pitch without out is linear in semitones");
      e.followsBendRange = true;
      return;
    }
    const std::vector<double> out = f.Numbers("out");
    if (out.size() != 2) f.Fail("out", "must be [min, max]");
    e.outMin = out[0], e.outMax = out[1];
    if (e.exponential && !(e.outMin * e.outMax > 0))
      f.Fail("out", "curve = \"exp\" needs min and max of one sign, neither 0");
    if (e.param == ExpressionParam::kPitch &&
        (std::abs(e.outMin) > kMaxBendRange || std::abs(e.outMax) > kMaxBendRange))
      f.Fail("out", "pitch is in semitones, within -96..96");
    if (e.param == ExpressionParam::kSpeed) {  // per second, as [[note]] speed; per tick here
      e.outMin /= def_.clock.hz;
      e.outMax /= def_.clock.hz;
    }
  }

  // [mpe] (docs/mpe.md): a zone as RPN 6 would set it, and the member channels' bend range.
  void ReadMpe() {
    const toml::table* m = c_.Sub("mpe");
    if (!m) return;
    TomlFields f(*m, file_, "mpe");
    f.Only({"zone", "members", "bend_range"});
    if (def_.polyphony == 0)
      f.Fail(f.Has("zone") ? "zone" : "members", "[mpe] needs [scene] polyphony");
    if (f.Has("zone")) {
      const std::string zone = f.String("zone");
      if (zone != "lower" && zone != "upper")
        f.Fail("zone", "\'" + EchoToken(zone) + "\' is not lower or upper");
      def_.mpe.zone = true;
      def_.mpe.upper = zone == "upper";
    } else if (f.Has("members")) {
      f.Fail("members", "needs zone = \"lower\" or \"upper\"");
    }
    def_.mpe.members = static_cast<int>(f.Integer("members", 15, 1, 15));
    def_.mpe.bendRange = f.Number("bend_range", 48.0, 0.0, kMaxBendRange);
  }

  LoadContext& c_;
  const std::string& file_ = c_.file;
  SceneDef& def_ = c_.def;
};

}  // namespace

void ReadExpressions(LoadContext& c) {
  ExpressionReader(c).Read();
}

}  // namespace msd::scene_load
