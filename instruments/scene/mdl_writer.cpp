#include "instruments/scene/mdl_writer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include "instruments/scene/scene_model.h"

namespace msd {
namespace {

// Numbers that read back to the same double.
std::string Digits17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

[[noreturn]] void Refuse(const std::string& element, const std::string& why) {
  throw ScriptError("export: " + element + ": " + why);
}

bool IsLabel(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

class Writer {
 public:
  explicit Writer(const SceneDef& def)
      : def_(def), model_(BuildSceneModel<double>(def, def.integrator, def.substeps)) {}

  std::string Text() {
    if (def_.dims != 1)
      Refuse("model", "the scene is " + std::to_string(def_.dims) + "-D; a .mdl model is 1-D");
    if (model_.ProxyCount() > 0)
      Refuse("model", "it has " + std::to_string(model_.ProxyCount()) +
                          " points between a macro's masses (proxies), which the export "
                          "does not write");
    // Positions are written as displacements from the model at load, as the mics hear them:
    // a plain link at its rest length is then mi.lib's spring (K (u1 - u2)) while its masses
    // keep their order.
    o_ << "# msdsynth export of " << def_.file << ": " << model_.MassCount() << " masses, "
       << model_.LinkCount() << " links (docs/mdl.md)\n";
    Labels();
    std::set<int> gravity;  // constant links written as their mass's massG
    for (int i = 0; i < model_.MassCount(); ++i) WriteMass(i, gravity);
    for (int l = 0; l < model_.LinkCount(); ++l)
      if (!gravity.count(l)) WriteLink(l);
    WritePorts();
    return o_.str();
  }

 private:
  // Each element's label: its name when that is a unique word, else m<id> or l<id>.
  void Labels() {
    std::set<std::string> used;
    auto pick = [&used](const std::string& name, const std::string& fallback) {
      std::string l = IsLabel(name) && !used.count(name) ? name : fallback;
      while (used.count(l)) l += "_";
      used.insert(l);
      return l;
    };
    std::multiset<std::string> names;
    for (int i = 0; i < model_.MassCount(); ++i) names.insert(model_.Directory().MassName(i));
    for (int l = 0; l < model_.LinkCount(); ++l) names.insert(model_.Directory().LinkName(l));
    auto unique = [&names](const std::string& n) { return names.count(n) == 1 ? n : ""; };
    for (int i = 0; i < model_.MassCount(); ++i)
      mass_.push_back(pick(unique(model_.Directory().MassName(i)),
                           "m" + std::to_string(model_.Masses().Id(i))));
    for (int l = 0; l < model_.LinkCount(); ++l)
      link_.push_back(
          pick(unique(model_.Directory().LinkName(l)), "l" + std::to_string(model_.Links().Id(l))));
  }

  std::string MassElement(int i) const {
    return "mass " + std::to_string(model_.Masses().Id(i)) + " (" + mass_[i] + ")";
  }
  std::string LinkElement(int l) const {
    return "link " + std::to_string(model_.Links().Id(l)) + " (" + link_[l] + ")";
  }

  void WriteMass(int i, std::set<int>& gravity) {
    if (!model_.Masses().IsMobile(i)) {
      o_ << "@" << mass_[i] << " ground 0.\n";
      return;
    }
    const double speed = model_.Masses().Speed(i, 0);
    const double x1 = speed == 0 ? 0.0 : -speed;
    int g = -1;
    for (int l = 0; l < model_.LinkCount(); ++l)
      if (model_.Links().Kind(l) == LinkKind::kSignedConstant && model_.Links().Mass1(l) == i &&
          !model_.Masses().IsMobile(model_.Links().Mass2(l)) && g < 0)
        g = l;
    if (g >= 0) {
      gravity.insert(g);
      o_ << "@" << mass_[i] << " massG " << Digits17(model_.Masses().Mass(i)) << " 0. "
         << Digits17(x1) << " " << Digits17(model_.Links().Power(g)) << "\n";
      return;
    }
    o_ << "@" << mass_[i] << " mass " << Digits17(model_.Masses().Mass(i)) << " 0. " << Digits17(x1)
       << "\n";
  }

  void WriteLink(int l) {
    const LinkKind kind = model_.Links().Kind(l);
    const int a = model_.Links().Mass1(l), b = model_.Links().Mass2(l);
    const double k = model_.Links().Stiffness(l), d = model_.Links().Damping(l);
    const std::string ends = " @" + mass_[a] + " @" + mass_[b] + " ";
    // The two masses' offset at load, which the displacements leave out.
    const double c = model_.Masses().Position(a, 0) - model_.Masses().Position(b, 0);
    if (kind == LinkKind::kSignedClipped) {
      Clipped(l, ends, c);
      return;
    }
    if (model_.Links().GroundDamping(l) != 0)
      Refuse(LinkElement(l), "ground damping has no .mdl form");
    if (kind == LinkKind::kPlain) {
      if (model_.Links().Power(l) != 1) Refuse(LinkElement(l), "P is not 1");
      if (model_.Links().MinLength(l) > 0 || std::isfinite(model_.Links().MaxLength(l)))
        Refuse(LinkElement(l), "Lmin or Lmax bounds its force");
      if (model_.Links().RestLength(l) != std::abs(c))
        Refuse(LinkElement(l), "its rest length is not its length at load");
      Linear(l, ends, k, d);
    } else if (kind == LinkKind::kSigned) {
      const double l0 = model_.Links().RestLength(l), lMin = model_.Links().MinLength(l);
      if (std::isfinite(model_.Links().MaxLength(l)))
        Refuse(LinkElement(l), "Lmax bounds its force");
      if (lMin > std::numeric_limits<double>::lowest()) {  // a contact at -T: x > -T
        if (lMin != l0) Refuse(LinkElement(l), "a bounded signed link is a contact: L0 = Lmin");
        o_ << "@" << link_[l] << " contact" << ends << Digits17(k) << " " << Digits17(d) << " "
           << Digits17(c - l0) << "\n";
        return;
      }
      if (l0 != c && k != 0) Refuse(LinkElement(l), "its rest length is not its offset at load");
      Linear(l, ends, k, d);
    } else if (kind == LinkKind::kSignedQuadratic || kind == LinkKind::kSignedCubic ||
               kind == LinkKind::kSignedPluck || kind == LinkKind::kSignedBow ||
               kind == LinkKind::kSignedBowSmooth) {
      if (c != 0) Refuse(LinkElement(l), "a non-linear .mdl link needs its masses together");
      const double p = model_.Links().Power(l);
      if (kind == LinkKind::kSignedPluck) {
        o_ << "@" << link_[l] << " nlPluck" << ends << Digits17(k) << " " << Digits17(p);
        if (d != 0) o_ << " " << Digits17(d);  // mi-gen~'s optional Z
        o_ << "\n";
      } else if (kind == LinkKind::kSignedBow || kind == LinkKind::kSignedBowSmooth) {
        o_ << "@" << link_[l] << " nlBow" << ends << Digits17(d) << " " << Digits17(p)
           << (kind == LinkKind::kSignedBowSmooth ? " 1" : "") << "\n";
      } else {
        o_ << "@" << link_[l] << (kind == LinkKind::kSignedCubic ? " nlSpring3" : " nlSpring2")
           << ends << Digits17(k) << " " << Digits17(p) << " " << Digits17(d) << "\n";
      }
    } else {
      Refuse(LinkElement(l),
             "a tangential, normal, table, series or lone constant link has "
             "no .mdl form");
    }
  }

  // kSignedClipped: nlSpringDamper K Q Kup Z, or with a threshold (Lmin = L0 = -T) nlContact.
  void Clipped(int l, const std::string& ends, double c) {
    const double l0 = model_.Links().RestLength(l), lMin = model_.Links().MinLength(l);
    if (std::isfinite(model_.Links().MaxLength(l))) Refuse(LinkElement(l), "Lmax bounds its force");
    const bool contact = lMin > std::numeric_limits<double>::lowest();
    if (contact && lMin != l0)
      Refuse(LinkElement(l), "a bounded clipped link is a contact: L0 = Lmin");
    if (!contact && l0 != c) Refuse(LinkElement(l), "its rest length is not its offset at load");
    o_ << "@" << link_[l] << (contact ? " nlContact" : " nlSpringDamper") << ends
       << Digits17(model_.Links().Stiffness(l)) << " " << Digits17(model_.Links().Power(l)) << " "
       << Digits17(model_.Links().GroundDamping(l)) << " " << Digits17(model_.Links().Damping(l));
    if (contact) o_ << " " << Digits17(c - l0);
    o_ << "\n";
  }

  void Linear(int l, const std::string& ends, double k, double d) {
    if (d == 0)
      o_ << "@" << link_[l] << " spring" << ends << Digits17(k) << "\n";
    else if (k == 0)
      o_ << "@" << link_[l] << " damper" << ends << Digits17(d) << "\n";
    else
      o_ << "@" << link_[l] << " springDamper" << ends << Digits17(k) << " " << Digits17(d) << "\n";
  }

  // Mics in channel order as outputs; force notes' masses as force inputs.
  void WritePorts() {
    int n = 0;
    for (const ListenDef& l : def_.listens) {
      const int i = model_.Directory().MassIndexOfId(l.mass);
      if (l.what == ListenWhat::kSpeed)
        Refuse("listen on " + MassElement(i), "a .mdl output is a position or a force");
      o_ << "@out" << ++n << (l.what == ListenWhat::kForce ? " frcOutput @" : " posOutput @")
         << mass_[i] << "\n";
    }
    n = 0;
    for (const NoteBinding& b : def_.notes) {
      if (b.type != ExciterKind::kForce) continue;
      for (int id : b.masses)
        o_ << "@in" << ++n << " frcInput @" << mass_[model_.Directory().MassIndexOfId(id)] << "\n";
    }
  }

  const SceneDef& def_;
  Model<double> model_;
  std::vector<std::string> mass_, link_;
  std::ostringstream o_;
};

}  // namespace

std::string MdlText(const SceneDef& def) {
  return Writer(def).Text();
}

}  // namespace msd
