# Independent physics checks of the generated 3-RRR kernel (README, "How kernels are verified"), included
# by tests/physics/CMakeLists.txt (which defines kedyn_physics_test). The oracle
# (rrr3_model.hpp) shares no code with the generator.

# The oracle alone.
kedyn_physics_test(test_rrr3_reference_self)

# The generated kernel against the oracle.
if(TARGET kedyn_rrr3)
  kedyn_physics_test(test_rrr3_kernel_specific kedyn_rrr3)
  kedyn_physics_test(test_rrr3_static kedyn_rrr3)
  kedyn_physics_test(test_rrr3_plane kedyn_rrr3)
  kedyn_physics_test(test_rrr3_singular_path kedyn_rrr3)
  kedyn_physics_test(test_rrr3_fdm kedyn_rrr3)
else()
  message(STATUS "tests/physics: target kedyn_rrr3 not defined; only the rrr3 oracle self test is built")
endif()
