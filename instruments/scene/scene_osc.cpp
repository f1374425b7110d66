// A scene's OSC stream (docs/osc.md): [osc] (one table: every, and optionally one entry) or
// [[osc]] (entries, each of which may give every; those that do must agree). TOML cannot
// hold both in one file. Read last, after everything an entry may name.
#include <map>
#include <string>
#include <utility>

#include "instruments/scene/scene_load_context.h"

namespace msd::scene_load {

namespace {

class OscReader {
 public:
  explicit OscReader(LoadContext& c) : c_(c) {}

  void Read() {
    const toml::node* n = c_.root.get("osc");
    if (!n) return;
    if (const toml::table* t = n->as_table()) {
      TomlFields f(*t, c_.file, "osc");
      ReadEntry(f, true);
      return;
    }
    ForEachTable(c_.root, c_.file, "osc",
                 [&](const TomlFields& f, const toml::table&) { ReadEntry(f, false); });
  }

 private:
  // An entry: what it sends (a get selector or a descriptor), of which masses or links, to
  // which address. A single [osc] without what is the default entry: massesPos of every mass.
  void ReadEntry(const TomlFields& f, bool single) {
    f.Only({"every", "what", "mass", "link", "address"});
    ReadEvery(f);
    if (single && !f.Has("what")) {
      if (f.Has("mass") || f.Has("link") || f.Has("address")) f.Fail("what", "is required");
      return;
    }
    OscEntryDef e;
    e.what = f.String("what");
    if (!ReadDescriptor(f, e) && !ReadSelector(f, e))
      f.Fail("what", "'" + EchoToken(e.what) +
                         "' is not a get selector (massesPos, massesSpeeds, massesForces, "
                         "linksLengths or linksLenghts, linksPos, or an L form) or a descriptor "
                         "(mean_position, "
                         "std_position, mean_speed, std_speed, mean_force, std_force, "
                         "mean_length, std_length)");
    e.address = Address(f);
    def_.osc.push_back(std::move(e));
  }

  // every: ticks between two sends, one for the whole stream.
  void ReadEvery(const TomlFields& f) {
    if (!f.Has("every")) return;
    const int every = static_cast<int>(f.Integer("every", 0, 1, 1 << 30));
    if (def_.oscEvery != 0 && def_.oscEvery != every)
      f.Fail("every", "is " + std::to_string(def_.oscEvery) + " in an earlier [[osc]] entry");
    def_.oscEvery = every;
  }

  // A descriptor is of the whole object (docs/osc.md); false when what is none.
  static bool ReadDescriptor(const TomlFields& f, OscEntryDef& e) {
    static const std::map<std::string, SourceKind> kDescriptors = {
        {"mean_position", SourceKind::kMeanPosition}, {"std_position", SourceKind::kStdPosition},
        {"mean_speed", SourceKind::kMeanSpeed},       {"std_speed", SourceKind::kStdSpeed},
        {"mean_force", SourceKind::kMeanForce},       {"std_force", SourceKind::kStdForce},
        {"mean_length", SourceKind::kMeanLength},     {"std_length", SourceKind::kStdLength}};
    const auto d = kDescriptors.find(e.what);
    if (d == kDescriptors.end()) return false;
    e.descriptor = true;
    e.source = d->second;
    if (f.Has("mass") || f.Has("link"))
      f.Fail(f.Has("mass") ? "mass" : "link",
             "a descriptor is of the whole object (as in [[map]]): no selection");
    return true;
  }

  // A get selector (its L form: by name), of the masses or links it names; false when what
  // is none.
  bool ReadSelector(const TomlFields& f, OscEntryDef& e) const {
    static const std::map<std::string, MsdSelector> kSelectors = {
        {"massesPos", MsdSelector::kMassesPos},       {"massesSpeeds", MsdSelector::kMassesSpeeds},
        {"massesForces", MsdSelector::kMassesForces}, {"linksLengths", MsdSelector::kLinksLengths},
        {"linksLenghts", MsdSelector::kLinksLengths},  // msd's spelling (issue 26)
        {"linksPos", MsdSelector::kLinksPos}};
    std::string sel = e.what;
    const bool byName =
        sel.size() > 1 && sel.back() == 'L' && kSelectors.count(sel.substr(0, sel.size() - 1));
    if (byName) sel.pop_back();
    const auto k = kSelectors.find(sel);
    if (k == kSelectors.end()) return false;
    e.byName = byName;
    e.selector = k->second;
    const bool links =
        e.selector == MsdSelector::kLinksLengths || e.selector == MsdSelector::kLinksPos;
    if (f.Has(links ? "mass" : "link"))
      f.Fail(links ? "mass" : "link",
             std::string("'") + e.what + "' selects " + (links ? "links (link)" : "masses (mass)"));
    if (!links && f.Has("mass")) e.ids = c_.masses.Resolve(f, "mass");
    if (links && f.Has("link")) e.ids = LinkIds(f);
    return true;
  }

  // link: one creation number of the scene's links, or a list of them.
  std::vector<int> LinkIds(const TomlFields& f) const {
    const long long count = static_cast<long long>(def_.links.size());
    std::vector<int> ids;
    auto one = [&](const toml::node& x) {
      const auto v = x.value<long long>();
      if (!x.is_integer() || !v || *v < 0 || *v >= count)
        f.Fail("link", "must be creation numbers of the scene's links (0 to " +
                           std::to_string(count - 1) + ")");
      ids.push_back(static_cast<int>(*v));
    };
    const toml::node* l = f.Node("link");
    if (const toml::array* a = l->as_array())
      for (const toml::node& x : *a) one(x);
    else
      one(*l);
    return ids;
  }

  // address: the entry's own OSC address; empty: /msd/<what> (docs/osc.md).
  static std::string Address(const TomlFields& f) {
    std::string address = f.String("address", "");
    if (!address.empty() && (address[0] != '/' || address.size() > 120 ||
                             address.find_first_of(" #*,?[]{}") != std::string::npos))
      f.Fail("address",
             "must be an OSC address: '/' then up to 119 characters, no spaces or "
             "# * , ? [ ] { }");
    return address;
  }

  LoadContext& c_;
  SceneDef& def_ = c_.def;
};

}  // namespace

void ReadOsc(LoadContext& c) {
  OscReader(c).Read();
}

}  // namespace msd::scene_load
