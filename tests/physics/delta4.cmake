# Independent physics checks of the generated 4-axis Delta kernel
# (robots/delta4.yaml; SPEC §13). Included by tests/physics/CMakeLists.txt
# (kedyn_physics_test is defined there; every <robot>.cmake is included).
# The oracle (delta4_model.hpp) shares no code with the generator: the shaft's
# spin comes from its explicit orientation, not from METHOD §8.

# The oracle alone.
kedyn_physics_test(test_delta4_reference_self)

# The generated kernel against the oracle.
if(TARGET kedyn_delta4)
  kedyn_physics_test(test_delta4_kernel kedyn_delta4)
else()
  message(STATUS "tests/physics: target kedyn_delta4 not defined; only the delta4 oracle self test is built")
endif()
