# tests for core/earth: add with sailforce_add_gtest()
