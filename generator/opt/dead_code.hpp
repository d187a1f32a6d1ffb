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

// After a pass rebuilt p's nodes into out (index[i]: node i's new index, or
// -1 when it is gone): p's guards, outputs and LU references, renumbered into
// out. A guard or the LU check stays before the first kept node that
// followed it.
void remap_statements(const Slp& p, const std::vector<int>& index, Slp& out);

}  // namespace kedyn
