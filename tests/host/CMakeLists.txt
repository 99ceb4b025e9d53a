# tests for core/host: add with sailforce_add_gtest()
