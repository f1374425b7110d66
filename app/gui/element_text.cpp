#include "app/gui/element_text.h"

#include <cstdio>

namespace msd::gui {

namespace {

std::string Named(const char* what, int id, const std::string& name) {
  std::string s = std::string(what) + " " + std::to_string(id);
  if (!name.empty()) s += " '" + name + "'";
  return s;
}

template <typename Label>
std::string List(const char* what, const std::vector<int>& ids, Label label) {
  std::string s = std::string(what);
  for (std::size_t i = 0; i < ids.size() && i < 6; ++i) s += (i ? ", " : " ") + label(ids[i]);
  if (ids.size() > 6) s += ", ... (" + std::to_string(ids.size()) + " in all)";
  return s;
}

}  // namespace

std::string MassLabel(const Model<double>& d, int massId) {
  const int m = d.Directory().MassIndexOfId(massId);
  return m < 0 ? "" : Named("mass", massId, d.Directory().MassName(m));
}

std::string LinkLabel(const Model<double>& d, int linkId) {
  const int l = d.Directory().LinkIndexOfId(linkId);
  if (l < 0) return "";
  char rest[48];
  std::snprintf(rest, sizeof rest, ", L0 %.6g", d.Links().RestLength(l));
  return Named("link", linkId, d.Directory().LinkName(l)) + ": mass " +
         std::to_string(d.Masses().Id(d.Links().Mass1(l))) + " - mass " +
         std::to_string(d.Masses().Id(d.Links().Mass2(l))) + rest;
}

std::string SelectionText(const Model<double>& d, const std::vector<int>& masses,
                          const std::vector<int>& links) {
  auto mass = [&](int id) {
    const int m = d.Directory().MassIndexOfId(id);
    return m < 0 ? std::to_string(id) : Named("", id, d.Directory().MassName(m)).substr(1);
  };
  auto link = [&](int id) {
    const int l = d.Directory().LinkIndexOfId(id);
    return l < 0 ? std::to_string(id) : Named("", id, d.Directory().LinkName(l)).substr(1);
  };
  std::string s;
  if (!masses.empty()) s += List(masses.size() == 1 ? "mass" : "masses", masses, mass);
  if (!links.empty())
    s += (s.empty() ? "" : "; ") + List(links.size() == 1 ? "link" : "links", links, link);
  return s.empty() ? "nothing selected" : s;
}

int GroupLinkCount(const Model<double>& d, const std::string& group) {
  int n = 0;
  for (int l = 0; l < d.LinkCount(); ++l) n += d.Directory().LinkName(l) == group;
  return n;
}

double GroupRestLength(const Model<double>& d, const std::string& group) {
  for (int l = 0; l < d.LinkCount(); ++l)
    if (d.Directory().LinkName(l) == group) return d.Links().RestLength(l);
  return -1;
}

}  // namespace msd::gui
