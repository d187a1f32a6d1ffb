# Independent physics checks of the generated Orthoglide kernel (README, "How kernels are verified"),
# included by tests/physics/CMakeLists.txt (which defines kedyn_physics_test).
# The oracle (orthoglide_model.hpp) shares no code with the generator.

# The oracle alone.
kedyn_physics_test(test_orthoglide_reference_self)

# The generated kernel against the oracle.
if(TARGET kedyn_orthoglide)
  kedyn_physics_test(test_orthoglide_kernel_specific kedyn_orthoglide)
  kedyn_physics_test(test_orthoglide_static kedyn_orthoglide)
  kedyn_physics_test(test_orthoglide_singular_path kedyn_orthoglide)
  kedyn_physics_test(test_orthoglide_fdm kedyn_orthoglide)
else()
  message(STATUS "tests/physics: target kedyn_orthoglide not defined; only the orthoglide oracle self test is built")
endif()
