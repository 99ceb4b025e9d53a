# tests for core/io: hostile files, names, processes
sailforce_add_gtest(test_io SOURCES test_files.cpp test_folders.cpp test_names.cpp test_process.cpp test_text.cpp LIBS sailforce::io)
