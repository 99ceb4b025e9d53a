# tests for core/api: add with sailforce_add_gtest()
sailforce_add_gtest(test_api_config_choice SOURCES test_config_choice.cpp LIBS sailforce::force_api)
