# tests for core/steering: add with sailforce_add_gtest()
