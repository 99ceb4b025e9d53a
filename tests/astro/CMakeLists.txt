# tests for core/astro: add with sailforce_add_gtest()
