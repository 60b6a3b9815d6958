#include "session/session_commands.hpp"

#include <array>
#include <cstddef>
#include <set>
#include <type_traits>
#include <variant>

#include "core/common/input_error.hpp"
#include "editing/style_transfer.hpp"
#include "render/transfer_function_spec.hpp"
#include "editing/sketch/sketch_operations.hpp"
#include "render/styles/lit_sphere.hpp"
#include "render/styles/style_json.hpp"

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

// Every command has an apply of its own (below). Most have no fields: nothing to read or write,
// no branch ids named. Those with fields overload these.
template <SessionCommandType Command>
void parseFields(const json&, const std::string&, Command&) {}
template <SessionCommandType Command>
void writeFields(const Command&, json&) {}
template <SessionCommandType Command>
std::vector<std::set<lwv::BranchId>> branchesNamed(const Command&) {
  return {};
}

// --- undo, redo: no step of their own ---------------------------------------------------------
void showUndoneOrRedone(const std::vector<lwv::BranchId>& rows, EditDocument& doc, RendererSession& renderer) {
  doc.takeChangedRows();
  if (renderer.setSplits(doc.splits())) renderer.setTables(doc.table());  // the regions first: the rows follow them
  else if (!rows.empty()) renderer.setTables(doc.table(), rows);
}
void applyCommand(const UndoCommand&, EditDocument& doc, RendererSession& renderer, const std::string&) {
  showUndoneOrRedone(doc.undo(), doc, renderer);
}
void applyCommand(const RedoCommand&, EditDocument& doc, RendererSession& renderer, const std::string&) {
  showUndoneOrRedone(doc.redo(), doc, renderer);
}

// --- the branch sets --------------------------------------------------------------------------
void applyCommand(const GroupCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, c.kCommand, [](BranchSets& sets) { sets.groupSelection(); });
}
void applyCommand(const UngroupCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, c.kCommand, [](BranchSets& sets) { sets.ungroupSelection(); });
}
void applyCommand(const LockCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, c.kCommand, [](BranchSets& sets) { sets.locks.insert(sets.selection.begin(), sets.selection.end()); });
}
void applyCommand(const UnlockCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, c.kCommand, [](BranchSets& sets) {
    for (auto b : sets.selection) sets.locks.erase(b);
  });
}
void applyCommand(const SelectNoneCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  editSets(doc, c.kCommand, [](BranchSets& sets) { sets.selection.clear(); });
}

// {"command":"select","branches":[ids],"mode":"replace"|"add"|"remove"}
void parseFields(const json& entry, const std::string& where, SelectCommand& c) {
  if (!entry.contains("branches")) throw InputError(where, "select needs 'branches' (branch ids)");
  c.branches = branchIds(entry, "branches", where);
  const std::string mode = entry.contains("mode") && entry["mode"].is_string() ? entry["mode"].get<std::string>()
                           : entry.contains("mode")                             ? "?"
                                                                                 : "replace";
  if (mode == "add") c.mode = lwv::SelectionMode::Add;
  else if (mode == "remove") c.mode = lwv::SelectionMode::Remove;
  else if (mode != "replace") throw InputError(where, "select 'mode' must be replace, add or remove");
}
void applyCommand(const SelectCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  const std::size_t rows = doc.table().rows();
  editSets(doc, c.kCommand, [&](BranchSets& sets) {
    if (c.mode == lwv::SelectionMode::Replace) sets.selection.clear();
    for (auto b : c.branches) {
      if (b >= rows) continue;
      if (c.mode == lwv::SelectionMode::Remove) sets.selection.erase(b);
      else sets.selection.insert(b);
    }
  });
}
void writeFields(const SelectCommand& c, json& j) {
  j["branches"] = c.branches;
  j["mode"] = c.mode == lwv::SelectionMode::Add ? "add" : c.mode == lwv::SelectionMode::Remove ? "remove" : "replace";
}
std::vector<std::set<lwv::BranchId>> branchesNamed(const SelectCommand& c) { return {c.branches}; }

// --- roll-up: the innermost drill-down undone ---------------------------------------------------
void applyCommand(const RollUpCommand& c, EditDocument& doc, RendererSession& renderer, const std::string& where) {
  doc.beginEdit(c.kCommand);
  const bool rolled = rollUp(doc);
  doc.endEdit();
  renderer.setTables(doc.table(), doc.takeChangedRows());
  if (!rolled) throw InputError(where, "roll-up: there is no drill-down to roll up");
}

// --- {"command":"style-transfer","from":[ids],"to":[ids]} ("to": default the selection) --------
void parseFields(const json& entry, const std::string& where, StyleTransferCommand& c) {
  c.from = branchIds(entry, "from", where);
  c.to = branchIds(entry, "to", where);
  if (c.from.empty()) throw InputError(where, "style-transfer needs 'from' (source branch ids)");
}
void applyCommand(const StyleTransferCommand& c, EditDocument& doc, RendererSession& renderer, const std::string& where) {
  doc.beginEdit(c.kCommand);
  const auto& to = c.to.empty() ? doc.sets().selection : c.to;
  if (to.empty()) {
    doc.cancelEdit();
    throw InputError(where, "style-transfer: no destination ('to' or a selection)");
  }
  transferStyle(doc, c.from, to);
  doc.endEdit();
  renderer.setTables(doc.table(), doc.takeChangedRows());
}
void writeFields(const StyleTransferCommand& c, json& j) {
  j["from"] = c.from;
  if (!c.to.empty()) j["to"] = c.to;
}
std::vector<std::set<lwv::BranchId>> branchesNamed(const StyleTransferCommand& c) { return {c.from, c.to}; }

// --- {"command":"style","style":{...}|null}: the selection's lit-sphere style ------------------
void parseFields(const json& entry, const std::string& where, StyleCommand& c) {
  if (!entry.contains("style")) throw InputError(where, "style needs 'style': {...} (or null to remove)");
  if (!entry["style"].is_null()) c.style = parseLitSphereStyle(entry["style"], where + " (style)");
}
void applyCommand(const StyleCommand& c, EditDocument& doc, RendererSession&, const std::string& where) {
  doc.beginEdit(c.kCommand);
  if (doc.sets().selection.empty()) {
    doc.cancelEdit();
    throw InputError(where, "style: select the branches to style first (magic wand, or a select command)");
  }
  LitSphereAssignment& a = doc.mutableLitSpheres();
  for (auto b : doc.sets().selection) {
    if (doc.sets().locks.count(b)) continue;  // locked: protected from edits, styles included
    if (c.style) a.styles[b] = *c.style;
    else a.styles.erase(b);
  }
  doc.endEdit();
}
void writeFields(const StyleCommand& c, json& j) { j["style"] = c.style ? litSphereStyleJson(*c.style) : json(); }

// --- {"command":"light","direction":[x,y,z]}: the one light of every style ---------------------
void parseFields(const json& entry, const std::string& where, LightCommand& c) {
  const auto& d = entry.contains("direction") ? entry["direction"] : json();
  if (!d.is_array() || d.size() != 3 || !d[0].is_number() || !d[1].is_number() || !d[2].is_number())
    throw InputError(where, "light needs 'direction': [x,y,z] (eye space: +x right, +y up, +z toward the viewer)");
  c.direction = {d[0].get<double>(), d[1].get<double>(), d[2].get<double>()};
  checkedLight(c.direction, where);  // kept as given (maps normalize it), so sessions round-trip exactly
}
void applyCommand(const LightCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  doc.beginEdit(c.kCommand);
  doc.mutableLitSpheres().light = c.direction;
  doc.endEdit();
}
void writeFields(const LightCommand& c, json& j) { j["direction"] = c.direction; }

// --- {"command":"set-tf","points":[[v,r,g,b,a],...],"branches":[ids]} ---------------------------
void parseFields(const json& entry, const std::string& where, SetTfCommand& c) {
  json tf{{"points", entry.contains("points") ? entry["points"] : json()}};
  c.points = parseTransferFunction(tf.dump(), where + " (set-tf)").points;
  if (entry.contains("branches")) {
    c.branches = branchIds(entry, "branches", where);
    if (c.branches.empty()) throw InputError(where, "set-tf 'branches' is empty (leave it out for every branch)");
  }
}
void applyCommand(const SetTfCommand& c, EditDocument& doc, RendererSession& renderer, const std::string&) {
  doc.beginEdit(c.kCommand);
  TransferFunctionSpec spec;
  spec.points = c.points;
  for (lwv::BranchId b = 0; b < doc.table().rows(); ++b) {
    if (doc.sets().locks.count(b) || (!c.branches.empty() && !c.branches.count(b))) continue;
    lwv::Rgba* row = doc.row(b);
    for (std::size_t i = 0; i < doc.table().bins(); ++i) row[i] = spec.at((static_cast<double>(i) + 0.5) / static_cast<double>(doc.table().bins()));
  }
  doc.endEdit();
  renderer.setTables(doc.table(), doc.takeChangedRows());
}
void writeFields(const SetTfCommand& c, json& j) {
  j["points"] = c.points;
  if (!c.branches.empty()) j["branches"] = c.branches;
}
std::vector<std::set<lwv::BranchId>> branchesNamed(const SetTfCommand& c) { return {c.branches}; }

// --- {"command":"set-tf2d","tf2d":{...}}: the 2-D widgets ------------------------------------------
void parseFields(const json& entry, const std::string& where, SetTf2dCommand& c) {
  if (!entry.contains("tf2d")) throw InputError(where, "set-tf2d needs 'tf2d': {\"property\",\"widgets\":[...]}");
  c.tf2d = transferFunction2DFrom(entry["tf2d"], where + " (set-tf2d)");
}
void applyCommand(const SetTf2dCommand& c, EditDocument& doc, RendererSession&, const std::string&) {
  doc.beginEdit(c.kCommand);
  doc.mutableWidgets2D() = c.tf2d;
  doc.endEdit();  // (the renderer follows in EditingSession::apply, as for styles)
}
void writeFields(const SetTf2dCommand& c, json& j) { j["tf2d"] = transferFunction2DJson(c.tf2d); }
std::vector<std::set<lwv::BranchId>> branchesNamed(const SetTf2dCommand& c) {  // the widgets confined to branches
  std::set<lwv::BranchId> ids;
  for (const auto& w : c.tf2d.function.widgets) ids.insert(w.branches.begin(), w.branches.end());
  return {ids};
}

// A command's entry: its functions above, reached from an operation that holds its struct.
template <SessionCommandType Command>
constexpr SessionCommand entryOf() {
  return {
      Command::kCommand,
      [](const json& entry, const std::string& where) -> SessionOperation {
        Command command;
        parseFields(entry, where, command);
        return command;
      },
      [](const SessionOperation& op, EditDocument& doc, RendererSession& renderer, const std::string& where) {
        applyCommand(std::get<Command>(op), doc, renderer, where);
      },
      [](const SessionOperation& op, json& entry) { writeFields(std::get<Command>(op), entry); },
      [](const SessionOperation& op) { return branchesNamed(std::get<Command>(op)); },
  };
}

// One entry per command of the SessionOperation variant, made from the variant itself: a command
// added there has its entry here (and does not compile without its applyCommand).
template <typename... Alternatives>
constexpr auto entriesFor(std::type_identity<std::variant<Alternatives...>>) {
  std::array<SessionCommand, (std::size_t{SessionCommandType<Alternatives>} + ...)> entries{};
  std::size_t next = 0;
  auto add = [&]<typename Alternative>(std::type_identity<Alternative>) {
    if constexpr (SessionCommandType<Alternative>) entries[next++] = entryOf<Alternative>();
  };
  (add(std::type_identity<Alternatives>{}), ...);
  return entries;
}

constexpr auto kCommands = entriesFor(std::type_identity<SessionOperation>{});

}  // namespace

const SessionCommand* findSessionCommand(const std::string& name) {
  for (const SessionCommand& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

const SessionCommand* commandOf(const SessionOperation& operation) {
  const char* name = commandName(operation);
  return name ? findSessionCommand(name) : nullptr;
}

}  // namespace lwv::kernel
