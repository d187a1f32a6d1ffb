# Independent physics checks of the generated Gough–Stewart kernel
# (robots/gough_stewart.yaml). Included by tests/physics/CMakeLists.txt
# (kedyn_physics_test is defined there). The oracle (gough_stewart_model.hpp)
# shares no code with the generator.

# The oracle alone.
kedyn_physics_test(test_gough_stewart_reference_self)
kedyn_physics_test(test_gough_stewart_reference_virtual_work)

# The generated kernel against the oracle.
if(TARGET kedyn_gough_stewart)
  kedyn_physics_test(test_gough_stewart_kernel_specific kedyn_gough_stewart)
  kedyn_physics_test(test_gough_stewart_static kedyn_gough_stewart)
  kedyn_physics_test(test_gough_stewart_singular kedyn_gough_stewart)
  kedyn_physics_test(test_gough_stewart_singular_path kedyn_gough_stewart)
  kedyn_physics_test(test_gough_stewart_fdm kedyn_gough_stewart)
  kedyn_physics_test(test_gough_stewart_wide_workspace kedyn_gough_stewart)
else()
  message(STATUS "tests/physics: target kedyn_gough_stewart not defined; only the Gough-Stewart oracle self test is built")
endif()
