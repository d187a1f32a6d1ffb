// How a constant of the straight-line program is spelled in C++: shared by
// the emitter and by the C++ text of the kernel's LU (slp/lu_solve.cpp).
#pragma once

#include <string>

namespace kedyn {

// "2.0", "0.15", "1e-18": shortest round-trip form, always a double literal.
std::string cpp_double(double v);

}  // namespace kedyn
