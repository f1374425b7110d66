#pragma once
// What the window says about the model's elements (issue 30): a mass's or link's creation
// number and name (what a save and an msd message name them by), a selection, and a link
// group's real count and rest length. No ImGui here: tests/gui checks the text.
#include <string>
#include <vector>

#include "engine/model.h"

namespace msd::gui {

// "mass 12 'm'" (no quotes without a name); "" when there is no such mass.
std::string MassLabel(const Model<double>& d, int massId);
// "link 7 'chain': mass 3 - mass 4, L0 0.25"; "" when there is no such link.
std::string LinkLabel(const Model<double>& d, int linkId);
// "masses 3 'm', 7 'm'; links 12 'chain'" (the first 6 of each, then how many in all).
std::string SelectionText(const Model<double>& d, const std::vector<int>& masses,
                          const std::vector<int>& links);
// The links named `group` in the model as it is now, and the rest length of the first (its
// length at creation when the file gave none); -1 when none is left.
int GroupLinkCount(const Model<double>& d, const std::string& group);
double GroupRestLength(const Model<double>& d, const std::string& group);

}  // namespace msd::gui
