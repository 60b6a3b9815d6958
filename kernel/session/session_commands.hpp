// The session's commands, {"command":NAME,...}: for each one its name, how it reads its own
// fields, what it does to the document and how it writes itself back — one entry per command in
// one table (session_commands.cpp). The parser, the interpreter and the writer each dispatched on
// the name by hand before, in three lists that had to agree.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "editing/edit_document.hpp"
#include "render/renderer_session.hpp"
#include "session/session.hpp"

namespace lwv::kernel {

struct SessionCommand {
  const char* name;
  /// Reads the entry's fields into `operation` (its name is set); throws InputError naming
  /// `where`. Null: the command has no fields.
  void (*parse)(const nlohmann::json& entry, const std::string& where, SessionOperation& operation);
  /// Applies a parsed operation as one undo step (undo and redo: none); throws InputError.
  void (*apply)(const SessionOperation& operation, EditDocument& document, RendererSession& renderer,
                const std::string& where);
  /// Adds the fields parse reads back to the same operation. Null: none.
  void (*write)(const SessionOperation& operation, nlohmann::json& entry);
};

/// The command of that name, or nullptr.
const SessionCommand* findSessionCommand(const std::string& name);

}  // namespace lwv::kernel
