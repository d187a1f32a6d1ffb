// Dead-code elimination: only nodes that reach gamma or a status check are
// kept (stage results that end up unused, e.g. a zero column, cost nothing).
#pragma once

#include <vector>

#include "slp/slp.hpp"

namespace kedyn {

// live[i]: node i is needed.
std::vector<bool> live_nodes(const Slp& p);

// Renumbers the program to its live nodes, preserving order.
Slp eliminate_dead_code(const Slp& p);

}  // namespace kedyn
