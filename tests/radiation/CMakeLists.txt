# tests for core/radiation: add with sailforce_add_gtest()
