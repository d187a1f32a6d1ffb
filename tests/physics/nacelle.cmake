# Independent physics checks of the generated nacelle kernels (robots/h4.yaml,
# robots/quattro.yaml; docs/robot-file.md, "The nacelle"). Included by tests/physics/CMakeLists.txt
# (kedyn_physics_test is defined there). One oracle (nacelle_model.hpp,
# parameterised by a robot description) shares no code with the generator;
# every test file is table-driven, one row per nacelle robot.

# The oracle alone.
kedyn_physics_test(test_nacelle_reference_self)

# The generated kernels against the oracle.
if(TARGET kedyn_h4 AND TARGET kedyn_quattro)
  foreach(t kernel_specific constraints static fdm singular_path)
    kedyn_physics_test(test_nacelle_${t} kedyn_h4 kedyn_quattro)
  endforeach()
else()
  message(STATUS "tests/physics: targets kedyn_h4 / kedyn_quattro not defined; only the nacelle oracle self test is built")
endif()
