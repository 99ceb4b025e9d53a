# tests for core/app: add with sailforce_add_gtest()
