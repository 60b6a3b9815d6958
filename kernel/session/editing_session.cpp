#include "session/editing_session.hpp"

#include <utility>

namespace lwv::kernel {

EditingSession::EditingSession(const PluginHost& host, const Bundle& bundle, const std::string& rendererName,
                               lwv::TransferFunctionTable initial)
    : host_(host), bundle_(bundle), document_(std::move(initial)), renderer_(host, rendererName, bundle) {
  renderer_.setTables(document_.table());
}

void EditingSession::run(const Session& session, const std::string& what, std::vector<OperationReport>* report) {
  runSession(session, host_, document_, renderer_, what, report);
}

void EditingSession::apply(const SessionOperation& operation, const std::string& where) {
  applyOperation(operation, host_, document_, renderer_, where);
}

}  // namespace lwv::kernel
