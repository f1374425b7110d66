#include "instruments/scene/mdl_scene.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace msd {
namespace {

// The engine link of a .mdl interaction (engine/signed_link.h): the signed difference,
// rest length 0 (mi.lib's springDamper), or -t with Lmin = -t for a contact of threshold t
// (mi.lib's collision).
LinkDef SignedLink(const mdl::MdlLink& l, int base) {
  LinkDef d;
  d.name = l.label;
  d.kind = LinkKind::kSigned;
  d.mass1 = base + l.mass1;
  d.mass2 = base + l.mass2;
  d.stiffness = l.k;
  d.damping = l.z;
  d.hasRestLength = true;
  d.restLength = 0.0;
  d.minLength = std::numeric_limits<double>::lowest();
  if (l.type == mdl::LinkType::kContact) {
    d.restLength = -l.threshold;
    d.minLength = -l.threshold;
  }
  // The non-linear interactions: their second coefficient in P (engine/signed_link.h).
  switch (l.type) {
    case mdl::LinkType::kNlSpringClipped:
    case mdl::LinkType::kNlContactClipped:
      // s = K, c = P, z = D, the upper stiffness in D2 (engine/signed_link.h, kSignedClipped).
      d.kind = LinkKind::kSignedClipped;
      d.groundDamping = l.kUp;
      if (l.type == mdl::LinkType::kNlContactClipped) {
        d.restLength = -l.threshold;
        d.minLength = -l.threshold;
      }
      break;
    case mdl::LinkType::kNlBowSmooth:
      d.kind = LinkKind::kSignedBowSmooth;
      break;
    case mdl::LinkType::kNlSpring2:
      d.kind = LinkKind::kSignedQuadratic;
      break;
    case mdl::LinkType::kNlSpring3:
      d.kind = LinkKind::kSignedCubic;
      break;
    case mdl::LinkType::kNlPluck:
      d.kind = LinkKind::kSignedPluck;
      break;
    case mdl::LinkType::kNlBow:
      d.kind = LinkKind::kSignedBow;
      break;
    default:
      return d;
  }
  d.power = l.q;
  return d;
}

}  // namespace

void AppendMdlModel(const mdl::MdlModel& model, SceneDef& def) {
  const int base = static_cast<int>(def.masses.size());
  for (const mdl::MdlMass& m : model.masses) {
    MassDef d;
    d.name = m.label;
    d.mass = m.m;
    d.mobile = m.type == mdl::MassType::kMass || m.type == mdl::MassType::kMassG ||
               m.type == mdl::MassType::kOsc;
    d.position.assign(1, m.x0);
    // x[-1] = X1, less mi-gen~'s speed a second (its X0 - V / rate).
    const double speed = (m.x0 - m.x1) + m.speed / def.clock.hz;
    if (d.mobile && speed != 0) d.speed.assign(1, speed);
    def.masses.push_back(std::move(d));
  }
  // An osc is a mass with its own spring and damper to the origin (mi.lib oscil: A = 2 -
  // (K + Z)/M, B = Z/M - 1): here an unnamed fixed mass at 0 and a signed link to it, made
  // after the file's masses so that the file's creation numbers are its order.
  for (std::size_t i = 0; i < model.masses.size(); ++i) {
    const mdl::MdlMass& m = model.masses[i];
    if (m.type != mdl::MassType::kOsc) continue;
    MassDef origin;
    origin.mobile = false;
    origin.position.assign(1, 0.0);
    def.masses.push_back(origin);
    mdl::MdlLink l;
    l.label = m.label;
    l.type = mdl::LinkType::kSpringDamper;
    l.mass1 = static_cast<int>(i);
    l.mass2 = static_cast<int>(def.masses.size()) - 1 - base;
    l.k = m.k;
    l.z = m.z;
    def.links.push_back(SignedLink(l, base));
  }
  // A massG's gravity: a constant force G from an unnamed fixed mass, the mass receiving -G
  // (mi.lib mass(m, grav), mi-gen~ compute_mass: (F - gravity) / M).
  for (std::size_t i = 0; i < model.masses.size(); ++i) {
    const mdl::MdlMass& m = model.masses[i];
    if (m.gravity == 0) continue;  // a massG, or mi-gen~'s mass or osc with a G
    MassDef origin;
    origin.mobile = false;
    origin.position.assign(1, 0.0);
    def.masses.push_back(origin);
    LinkDef g;
    g.name = m.label;
    g.kind = LinkKind::kSignedConstant;
    g.mass1 = base + static_cast<int>(i);
    g.mass2 = static_cast<int>(def.masses.size()) - 1;
    g.power = m.gravity;
    g.hasRestLength = true;
    g.minLength = std::numeric_limits<double>::lowest();
    def.links.push_back(g);
  }
  for (const mdl::MdlLink& l : model.links) def.links.push_back(SignedLink(l, base));
  for (const mdl::MdlProxy& p : model.proxies) {
    SceneDef::ProxyDef d;
    d.proxy = base + p.mass;
    for (const mdl::MdlPoint& q : p.points) {
      d.masses.push_back(base + q.mass);
      d.weights.push_back(q.weight);
    }
    def.proxies.push_back(std::move(d));
  }
}

SceneDef SceneFromMdlText(std::string_view text, const std::string& path, double sampleRate) {
  mdl::MdlModel model;
  try {
    model = mdl::ParseMdl(text, path);
  } catch (const mdl::MdlError& e) {
    throw ScriptError(e.what());
  }
  SceneDef def;
  def.file = path;
  def.name = std::filesystem::path(path).stem().string();
  def.dims = 1;
  def.clock.kind = Clock::Kind::kAudio;
  def.clock.hz = sampleRate;
  def.sourceText = text;
  def.gain = 1.0f;
  def.defaultSeconds = 2.0;
  def.defaultNoteSeconds = kMdlDefaultNoteSeconds;
  AppendMdlModel(model, def);
  // Links: the osc links come first, then the file's; CC k sets audioParam k of the file's.
  const int fileLinks = static_cast<int>(def.links.size() - model.links.size());
  // Outputs: one channel each, in file order (kMaxMdlOutputs of them at most).
  static_assert(mdl::kMaxMdlOutputs <= kMaxChannels, "a .mdl output is a scene channel");
  def.channels = std::max<int>(1, static_cast<int>(model.outputs.size()));
  // A point between a macro's masses is heard as the weighted sum of theirs (a mic each, its
  // gain the weight, on the one channel), and pushed as the weighted share of the force.
  for (std::size_t c = 0; c < model.outputs.size(); ++c)
    for (const mdl::MdlPoint& p : model.outputs[c].points) {
      ListenDef l;
      l.mass = p.mass;
      l.gain = p.weight;
      l.what = model.outputs[c].type == mdl::OutputType::kForce ? ListenWhat::kForce
                                                                : ListenWhat::kPosition;
      l.channel = static_cast<int>(c);
      l.line = model.outputs[c].line;
      def.listens.push_back(l);
    }
  std::vector<std::pair<double, NoteBinding>> byWeight;  // one binding a weight
  for (const mdl::MdlPort& in : model.forceInputs)
    for (const mdl::MdlPoint& p : in.points) {
      auto it = std::find_if(byWeight.begin(), byWeight.end(),
                             [&](const auto& b) { return b.first == p.weight; });
      if (it == byWeight.end()) {
        NoteBinding n;
        n.type = ExciterKind::kForce;
        n.force = kMdlImpulse * p.weight;
        n.line = in.line;
        byWeight.emplace_back(p.weight, n);
        it = byWeight.end() - 1;
      }
      it->second.masses.push_back(p.mass);
    }
  for (auto& [w, n] : byWeight) def.notes.push_back(std::move(n));
  for (std::size_t a = 0; a < model.audioParams.size() && a < 8; ++a) {
    const mdl::MdlAudioParam& p = model.audioParams[a];
    for (const CcParam param : {CcParam::kStiffness, CcParam::kDamping}) {
      CcBinding b;
      b.cc = static_cast<int>(a) + 1;
      b.param = param;
      b.outMin = p.min;
      b.outMax = p.max;
      b.line = p.line;
      for (std::size_t i = 0; i < model.links.size(); ++i) {
        const int uses =
            param == CcParam::kStiffness ? model.links[i].kParam : model.links[i].zParam;
        if (uses == static_cast<int>(a)) b.links.push_back(fileLinks + static_cast<int>(i));
      }
      if (!b.links.empty()) def.ccs.push_back(b);
    }
  }
  return def;
}

SceneDef SceneFromMdlFile(const std::string& path, double sampleRate) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScriptError(path + ":0: file: cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return SceneFromMdlText(s.str(), path, sampleRate);
}

}  // namespace msd
