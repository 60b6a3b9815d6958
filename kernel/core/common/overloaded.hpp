// The visitor of std::visit made of one lambda per alternative:
//   std::visit(Overloaded{[](const A& a) {...}, [](const B& b) {...}}, variant);
#pragma once

namespace lwv::kernel {

template <typename... Functions>
struct Overloaded : Functions... {
  using Functions::operator()...;
};
template <typename... Functions>
Overloaded(Functions...) -> Overloaded<Functions...>;  // (clang before 17 deduces no aggregate's arguments without it)

}  // namespace lwv::kernel
