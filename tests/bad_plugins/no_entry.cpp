// A shared library with no sailforce entry point at all.
extern "C" __attribute__((visibility("default"))) int sailforce_not_a_plugin() { return 42; }
