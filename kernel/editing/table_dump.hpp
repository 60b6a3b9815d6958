// The editing model's tables as deterministic JSON text (`lwv apply --dump-tf`, the tests'
// comparisons): issue 23 item 2 moved it beside the model it dumps.
#pragma once

#include <string>

#include <lwv/transfer_function.hpp>

#include "render/transfer_function_2d_spec.hpp"

namespace lwv::kernel {

/// The tables as deterministic JSON text: {"bins":B,"branches":[{"id","style":{...},"rgba":[[r,g,b,a]...]}]}
/// with 6 significant digits, one branch per line.
std::string dumpTables(const lwv::TransferFunctionTable& table);
/// The same, with the 2-D widgets after the branches ("widgets2d": the set-tf2d form) when there
/// are any: without widgets, the text dumpTables(table) gives.
std::string dumpTables(const lwv::TransferFunctionTable& table, const TransferFunction2DSpec& widgets);

}  // namespace lwv::kernel
