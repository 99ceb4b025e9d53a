# tests for core/api: add with sailforce_add_gtest()
