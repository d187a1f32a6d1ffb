# Independent physics checks of the generated Delta kernel (robots/delta.yaml).
# Included by tests/physics/CMakeLists.txt (kedyn_physics_test is defined there).
# The oracle (delta_model.hpp) shares no code with the generator.

# The oracle alone.
kedyn_physics_test(test_delta_reference_self)

# The generated kernel against the oracle.
if(TARGET kedyn_delta)
  kedyn_physics_test(test_delta_kernel_specific kedyn_delta)
  kedyn_physics_test(test_delta_static kedyn_delta)
  kedyn_physics_test(test_delta_singular kedyn_delta)
  kedyn_physics_test(test_delta_singular_path kedyn_delta)
  kedyn_physics_test(test_delta_fdm kedyn_delta)
else()
  message(STATUS "tests/physics: target kedyn_delta not defined; only the Delta oracle self test is built")
endif()
