// The plan of a JSON record's walk (io/json_plan.hpp): each slot's members from the form table,
// the tree of the members of interest, and the check that a query can work.
#include "io/json_plan.hpp"

#include <algorithm>
#include <stdexcept>

namespace rotconv::io {

namespace json_detail {

SlotPlan plan_slot(const JsonSlot& s) {
  SlotPlan p;
  p.slot = s;
  auto number = [](std::string name, int first) { return BareMember{std::move(name), 1, false, first}; };
  switch (s.kind) {
    case JsonSlot::Kind::Vector:
      p.key = "vector";
      p.size = 3;
      p.alternatives.push_back({{number("x", 0), number("y", 1), number("z", 2)}, false});
      break;
    case JsonSlot::Kind::Numbers:
      p.size = s.count;
      p.flatten = true;
      break;
    case JsonSlot::Kind::Rotation: {
      // The form's member and its ways with bare members, from the form table.
      const core::Form& f = s.form;
      const core::FormDescriptor& d = f.descriptor();
      p.key = d.json_key;
      p.size = f.size();
      for (int w = 0; w < d.json_way_count; ++w) {
        Alternative a{{}, true};
        for (int m = 0; m < d.json_ways[w].count; ++m) {
          const core::JsonMember& jm = d.json_ways[w].members[m];
          a.members.push_back({jm.name ? jm.name : f.euler_key(), jm.count, jm.count > 1, jm.first});
        }
        p.alternatives.push_back(std::move(a));
      }
      p.matrix = d.layout == core::Layout::Matrix;
      while (p.matrix && p.rows * p.rows < p.size) ++p.rows;  // rows of rows: 3 or 4
      break;
    }
  }
  for (auto& a : p.alternatives)
    for (auto& m : a.members) m.shown = dq(m.name);
  p.shown_key = dq(p.key);
  return p;
}

JsonPlan make_plan(const JsonQuery& query) {
  JsonPlan p;
  p.carry = query.carry;
  p.extra_option = query.extra_option;
  p.extra_default = query.extra_default;
  p.stamps = query.stamps;
  p.extra_spelled = joined(query.extra, ".");
  auto path_node = [&](const std::vector<std::string>& path) -> Node& {
    Node* n = &p.root;
    for (const auto& step : path) {
      Node* c = n->child(step);
      if (!c) {
        n->children.push_back(Node{step, {}, {}});
        c = &n->children.back();
      }
      n = c;
    }
    return *n;
  };
  p.total = query.extra_option.empty() ? 0 : 1;  // the extra first (read() puts it there)
  p.targets_with_key.resize(query.slots.size());
  p.targets_bare.resize(query.slots.size());
  for (std::size_t s = 0; s < query.slots.size(); ++s) {
    SlotPlan plan = plan_slot(query.slots[s]);
    plan.base = p.total;
    p.total += static_cast<std::size_t>(plan.size);
    p.slots.push_back(plan);
    // The members that read the slot from an object: its own member, its bare members.
    auto members = [&](Node& into, bool with_key, bool root) {
      if (with_key && !plan.key.empty()) into.children.push_back(Node{plan.key, {}, {Capture::Kind::FormValue, int(s)}});
      for (std::size_t a = 0; a < plan.alternatives.size(); ++a) {
        if (root && !plan.alternatives[a].at_root) continue;
        for (std::size_t m = 0; m < plan.alternatives[a].members.size(); ++m)
          into.children.push_back(
              Node{plan.alternatives[a].members[m].name, {}, {Capture::Kind::Bare, int(s), int(a), int(m)}});
      }
    };
    p.targets_with_key[s].push_back(Node{});
    members(p.targets_with_key[s].front(), true, false);
    p.targets_bare[s].push_back(Node{});
    members(p.targets_bare[s].front(), false, false);
    if (query.slots[s].path.empty()) members(p.root, true, true);
    else path_node(query.slots[s].path).capture = {Capture::Kind::Target, int(s)};
  }
  if (!query.extra.empty()) path_node(query.extra).capture = {Capture::Kind::Extra};
  // "units" is rotconv's member, checked in every record (also of forms without angles, where
  // it says nothing: a "units" that rotconv's output replaces must have meant deg or rad).
  if (!p.root.child("units")) p.root.children.push_back(Node{"units", {}, {Capture::Kind::Units}});
  return p;
}

}  // namespace json_detail

using namespace json_detail;

void check_query(const JsonQuery& query) {
  // The members each slot without a path reads at the root are its own: no other slot's, and
  // not the first step of a path given.
  std::vector<std::pair<std::string, std::size_t>> claimed;  // a root member, and the slot that reads it
  for (std::size_t s = 0; s < query.slots.size(); ++s) {
    const JsonSlot& slot = query.slots[s];
    if (!slot.path.empty()) continue;
    if (slot.kind == JsonSlot::Kind::Numbers)
      throw std::invalid_argument("with JSON input, --cols PATH,PATH names the member of each operand "
                                  "(an array of the unknown numbers, then the known rotation)");
    const SlotPlan p = plan_slot(slot);
    std::vector<std::string> names;
    if (!p.key.empty()) names.push_back(p.key);
    for (const auto& a : p.alternatives)
      if (a.at_root)
        for (const auto& m : a.members) names.push_back(m.name);
    for (const auto& name : names) {
      for (const auto& [n, other] : claimed)
        if (n == name && other != s)
          throw std::invalid_argument(fmt::format("with JSON input, operands {} and {} would both read the member "
                                                  "\"{}\": --cols PATH,PATH,... says where each one is",
                                                  other + 1, s + 1, name));
      claimed.emplace_back(name, s);
    }
  }
  // Each path given, and what names it in messages.
  std::vector<std::pair<std::vector<std::string>, std::string>> paths;
  for (const auto& s : query.slots)
    if (!s.path.empty()) paths.emplace_back(s.path, "--cols " + escaped(s.spelled));
  if (!query.extra.empty()) {
    const std::string spelled = escaped(joined(query.extra, "."));
    paths.emplace_back(query.extra, query.extra_default ? fmt::format("the time's member \"{}\" ({} names another)",
                                                                      spelled, query.extra_option)
                                                        : query.extra_option + " " + spelled);
  }
  for (const auto& [path, named] : paths)
    for (const auto& [n, s] : claimed)
      if (path.front() == n)
        throw std::invalid_argument(fmt::format("with JSON input, {} names the member \"{}\", which operand {} "
                                                "reads: --cols PATH says where the operand is",
                                                named, n, s + 1));
  // A path may not run through another's end.
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      const auto& a = paths[i].first;
      const auto& b = paths[j].first;
      const std::size_t common = std::min(a.size(), b.size());
      if (std::equal(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(common), b.begin()))
        throw std::invalid_argument(fmt::format("with JSON input, {} and {} {}", paths[i].second, paths[j].second,
                                                a.size() == b.size() ? "name the same member"
                                                                     : "overlap: one is inside the other"));
    }
}

}  // namespace rotconv::io
