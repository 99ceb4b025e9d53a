# The integrators of the stepper table (core/host/src/steppers/) on their own: no plugin needed.
sailforce_add_gtest(test_simulation_steppers SOURCES test_steppers.cpp LIBS sailforce::sailforce)
