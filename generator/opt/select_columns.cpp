#include "opt/select_columns.hpp"

#include <stdexcept>

#include "opt/dead_code.hpp"

namespace kedyn {

namespace {

std::vector<int> pick(const std::vector<int>& matrix, size_t rows, size_t n, const std::vector<size_t>& columns) {
  if (matrix.size() != rows * n) throw std::logic_error("select_columns: not a rows x n matrix");
  std::vector<int> out;
  for (size_t i = 0; i < rows; ++i)
    for (size_t c : columns) out.push_back(matrix[i * n + c]);
  return out;
}

}  // namespace

Slp select_columns(const Slp& p, size_t rows, size_t n, const std::vector<size_t>& columns) {
  Slp out = p;
  if (p.lu.n > 0) {
    const size_t m = static_cast<size_t>(p.lu.m);
    out.lu.b = pick(p.lu.b, static_cast<size_t>(p.lu.n), m, columns);
    if (p.lu.mapped()) out.lu.offset = pick(p.lu.offset, static_cast<size_t>(p.lu.n), m, columns);
    out.lu.m = static_cast<int>(columns.size());
    if (!p.outputs.empty()) out.outputs = pick(p.outputs, static_cast<size_t>(p.lu.n), m, columns);
  } else {
    out.outputs = pick(p.outputs, rows, n, columns);
  }
  return eliminate_dead_code(out);
}

}  // namespace kedyn
