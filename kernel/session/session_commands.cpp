#include "session/session_commands.hpp"

#include <array>
#include <set>

#include "common/input_error.hpp"
#include "editing/style_transfer.hpp"
#include "render/transfer_function_spec.hpp"
#include "sketch/sketch_operations.hpp"
#include "styles/lit_sphere.hpp"
#include "styles/style_json.hpp"

namespace lwv::kernel {

namespace {

using nlohmann::json;

// The branch ids of entry[key] (none when absent).
std::set<lwv::BranchId> branchIds(const json& entry, const char* key, const std::string& where) {
  std::set<lwv::BranchId> out;
  if (!entry.contains(key)) return out;
  if (!entry[key].is_array()) throw InputError(where, std::string("'") + key + "' must be an array of branch ids");
  for (const auto& v : entry[key]) {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() > 65535)
      throw InputError(where, std::string("'") + key + "' holds something that is not a branch id");
    out.insert(static_cast<lwv::BranchId>(v.get<std::uint64_t>()));
  }
  return out;
}

// One undo step that changes the branch sets only.
template <typename Change>
void editSets(EditDocument& doc, const std::string& label, Change&& change) {
  doc.beginEdit(label);
  change(doc.mutableSets());
  doc.endEdit();
}

// --- undo, redo: no step of their own ---------------------------------------------------------
void applyUndoOrRedo(const SessionOperation& op, EditDocument& doc, RendererSession& renderer, const std::string&) {
  const auto rows = op.name == "undo" ? doc.undo() : doc.redo();
  doc.takeChangedRows();
  if (renderer.setSplits(doc.splits())) renderer.setTables(doc.table());  // the regions first: the rows follow them
  else if (!rows.empty()) renderer.setTables(doc.table(), rows);
}

// --- the branch sets --------------------------------------------------------------------------
void applyGroup(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, op.name, [](BranchSets& sets) { sets.groupSelection(); });
}
void applyUngroup(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, op.name, [](BranchSets& sets) { sets.ungroupSelection(); });
}
void applyLock(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, op.name, [](BranchSets& sets) { sets.locks.insert(sets.selection.begin(), sets.selection.end()); });
}
void applyUnlock(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, op.name, [](BranchSets& sets) {
    for (auto b : sets.selection) sets.locks.erase(b);
  });
}
void applySelectNone(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, op.name, [](BranchSets& sets) { sets.selection.clear(); });
}

// {"command":"select","branches":[ids],"mode":"replace"|"add"|"remove"}
void parseSelect(const json& entry, const std::string& where, SessionOperation& o) {
  if (!entry.contains("branches")) throw InputError(where, "select needs 'branches' (branch ids)");
  o.selectBranches = branchIds(entry, "branches", where);
  const std::string mode = entry.contains("mode") && entry["mode"].is_string() ? entry["mode"].get<std::string>()
                           : entry.contains("mode")                             ? "?"
                                                                                 : "replace";
  if (mode == "add") o.selectMode = lwv::SelectionMode::Add;
  else if (mode == "remove") o.selectMode = lwv::SelectionMode::Remove;
  else if (mode != "replace") throw InputError(where, "select 'mode' must be replace, add or remove");
}
void applySelect(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  const std::size_t rows = doc.table().rows();
  editSets(doc, op.name, [&](BranchSets& sets) {
    if (op.selectMode == lwv::SelectionMode::Replace) sets.selection.clear();
    for (auto b : op.selectBranches) {
      if (b >= rows) continue;
      if (op.selectMode == lwv::SelectionMode::Remove) sets.selection.erase(b);
      else sets.selection.insert(b);
    }
  });
}
void writeSelect(const SessionOperation& op, json& j) {
  j["branches"] = op.selectBranches;
  j["mode"] = op.selectMode == lwv::SelectionMode::Add ? "add" : op.selectMode == lwv::SelectionMode::Remove ? "remove" : "replace";
}

// --- roll-up: the innermost drill-down undone ---------------------------------------------------
void applyRollUp(const SessionOperation& op, EditDocument& doc, RendererSession& renderer, const std::string& where) {
  doc.beginEdit(op.name);
  const bool rolled = rollUp(doc);
  doc.endEdit();
  renderer.setTables(doc.table(), doc.takeChangedRows());
  if (!rolled) throw InputError(where, "roll-up: there is no drill-down to roll up");
}

// --- {"command":"style-transfer","from":[ids],"to":[ids]} ("to": default the selection) --------
void parseStyleTransfer(const json& entry, const std::string& where, SessionOperation& o) {
  o.styleSource = branchIds(entry, "from", where);
  o.styleDestination = branchIds(entry, "to", where);
  if (o.styleSource.empty()) throw InputError(where, "style-transfer needs 'from' (source branch ids)");
}
void applyStyleTransfer(const SessionOperation& op, EditDocument& doc, RendererSession& renderer, const std::string& where) {
  doc.beginEdit(op.name);
  const auto& to = op.styleDestination.empty() ? doc.sets().selection : op.styleDestination;
  if (to.empty()) {
    doc.cancelEdit();
    throw InputError(where, "style-transfer: no destination ('to' or a selection)");
  }
  transferStyle(doc, op.styleSource, to);
  doc.endEdit();
  renderer.setTables(doc.table(), doc.takeChangedRows());
}
void writeStyleTransfer(const SessionOperation& op, json& j) {
  j["from"] = op.styleSource;
  if (!op.styleDestination.empty()) j["to"] = op.styleDestination;
}

// --- {"command":"style","style":{...}|null}: the selection's lit-sphere style ------------------
void parseStyle(const json& entry, const std::string& where, SessionOperation& o) {
  if (!entry.contains("style")) throw InputError(where, "style needs 'style': {...} (or null to remove)");
  if (!entry["style"].is_null()) o.litSphere = parseLitSphereStyle(entry["style"], where + " (style)");
}
void applyStyle(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string& where) {
  doc.beginEdit(op.name);
  if (doc.sets().selection.empty()) {
    doc.cancelEdit();
    throw InputError(where, "style: select the branches to style first (magic wand, or a select command)");
  }
  LitSphereAssignment& a = doc.mutableLitSpheres();
  for (auto b : doc.sets().selection) {
    if (doc.sets().locks.count(b)) continue;  // locked: protected from edits, styles included
    if (op.litSphere) a.styles[b] = *op.litSphere;
    else a.styles.erase(b);
  }
  doc.endEdit();
}
void writeStyle(const SessionOperation& op, json& j) { j["style"] = op.litSphere ? litSphereStyleJson(*op.litSphere) : json(); }

// --- {"command":"light","direction":[x,y,z]}: the one light of every style ---------------------
void parseLight(const json& entry, const std::string& where, SessionOperation& o) {
  const auto& d = entry.contains("direction") ? entry["direction"] : json();
  if (!d.is_array() || d.size() != 3 || !d[0].is_number() || !d[1].is_number() || !d[2].is_number())
    throw InputError(where, "light needs 'direction': [x,y,z] (eye space: +x right, +y up, +z toward the viewer)");
  o.light = {d[0].get<double>(), d[1].get<double>(), d[2].get<double>()};
  checkedLight(o.light, where);  // kept as given (maps normalize it), so sessions round-trip exactly
}
void applyLight(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  doc.beginEdit(op.name);
  doc.mutableLitSpheres().light = op.light;
  doc.endEdit();
}
void writeLight(const SessionOperation& op, json& j) { j["direction"] = op.light; }

// --- {"command":"set-tf","points":[[v,r,g,b,a],...],"branches":[ids]} ---------------------------
void parseSetTf(const json& entry, const std::string& where, SessionOperation& o) {
  json tf{{"points", entry.contains("points") ? entry["points"] : json()}};
  o.tfPoints = parseTransferFunction(tf.dump(), where + " (set-tf)").points;
  if (entry.contains("branches")) {
    o.tfBranches = branchIds(entry, "branches", where);
    if (o.tfBranches.empty()) throw InputError(where, "set-tf 'branches' is empty (leave it out for every branch)");
  }
}
void applySetTf(const SessionOperation& op, EditDocument& doc, RendererSession& renderer, const std::string&) {
  doc.beginEdit(op.name);
  TransferFunctionSpec spec;
  spec.points = op.tfPoints;
  for (lwv::BranchId b = 0; b < doc.table().rows(); ++b) {
    if (doc.sets().locks.count(b) || (!op.tfBranches.empty() && !op.tfBranches.count(b))) continue;
    lwv::Rgba* row = doc.row(b);
    for (std::size_t i = 0; i < doc.table().bins(); ++i) row[i] = spec.at((static_cast<double>(i) + 0.5) / static_cast<double>(doc.table().bins()));
  }
  doc.endEdit();
  renderer.setTables(doc.table(), doc.takeChangedRows());
}
void writeSetTf(const SessionOperation& op, json& j) {
  j["points"] = op.tfPoints;
  if (!op.tfBranches.empty()) j["branches"] = op.tfBranches;
}

// --- {"command":"set-tf2d","tf2d":{...}}: the 2-D widgets ------------------------------------------
void parseSetTf2d(const json& entry, const std::string& where, SessionOperation& o) {
  if (!entry.contains("tf2d")) throw InputError(where, "set-tf2d needs 'tf2d': {\"property\",\"widgets\":[...]}");
  o.tf2d = transferFunction2DFrom(entry["tf2d"], where + " (set-tf2d)");
}
void applySetTf2d(const SessionOperation& op, EditDocument& doc, RendererSession&, const std::string&) {
  doc.beginEdit(op.name);
  doc.mutableWidgets2D() = op.tf2d;
  doc.endEdit();  // (the renderer follows in applyOperation, as for styles)
}
void writeSetTf2d(const SessionOperation& op, json& j) { j["tf2d"] = transferFunction2DJson(op.tf2d); }

const std::array<SessionCommand, 14> kCommands{{
    {"undo", nullptr, applyUndoOrRedo, nullptr},
    {"redo", nullptr, applyUndoOrRedo, nullptr},
    {"group", nullptr, applyGroup, nullptr},
    {"ungroup", nullptr, applyUngroup, nullptr},
    {"lock", nullptr, applyLock, nullptr},
    {"unlock", nullptr, applyUnlock, nullptr},
    {"select-none", nullptr, applySelectNone, nullptr},
    {"select", parseSelect, applySelect, writeSelect},
    {"roll-up", nullptr, applyRollUp, nullptr},
    {"style-transfer", parseStyleTransfer, applyStyleTransfer, writeStyleTransfer},
    {"style", parseStyle, applyStyle, writeStyle},
    {"light", parseLight, applyLight, writeLight},
    {"set-tf", parseSetTf, applySetTf, writeSetTf},
    {"set-tf2d", parseSetTf2d, applySetTf2d, writeSetTf2d},
}};

}  // namespace

const SessionCommand* findSessionCommand(const std::string& name) {
  for (const SessionCommand& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

}  // namespace lwv::kernel
