// The session's commands, {"command":NAME,...}: for each one its name, how it reads its own
// fields, what it does to the document and how it writes itself back — one entry per command in
// one table (session_commands.cpp), made from each command struct of the SessionOperation variant
// (session_operation.hpp). The parser, the interpreter and the writer each dispatched on the name
// by hand before, in three lists that had to agree.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "editing/edit_document.hpp"
#include "render/renderer_session.hpp"
#include "session/session_operation.hpp"

namespace lwv::kernel {

struct SessionCommand {
  const char* name;
  /// Reads the entry {"command":name,...} into the command's struct; throws InputError naming `where`.
  SessionOperation (*parse)(const nlohmann::json& entry, const std::string& where);
  /// Applies an operation holding this command as one undo step (undo and redo: none); throws
  /// InputError.
  void (*apply)(const SessionOperation& operation, EditDocument& document, RendererSession& renderer,
                const std::string& where);
  /// Adds the fields parse reads back to the same command (the entry holds "command" already).
  void (*write)(const SessionOperation& operation, nlohmann::json& entry);
  /// The sets of branch ids the command names (none for most), each checked against the bundle
  /// before a session runs: parse cannot, it knows no bundle.
  std::vector<std::set<lwv::BranchId>> (*branchesNamed)(const SessionOperation& operation);
};

/// The command of that name, or nullptr.
const SessionCommand* findSessionCommand(const std::string& name);

/// The command an operation holds, or nullptr when it is of another kind (a tool, a sketch, ...).
const SessionCommand* commandOf(const SessionOperation& operation);

}  // namespace lwv::kernel
