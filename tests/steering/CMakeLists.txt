# tests for core/steering
sailforce_add_gtest(test_steering_cone_angle
  SOURCES test_cone_angle.cpp
  LIBS sailforce::steering)
sailforce_add_gtest(test_steering_attitude
  SOURCES test_attitude.cpp
  LIBS sailforce::steering)
