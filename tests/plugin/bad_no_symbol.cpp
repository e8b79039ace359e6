// A shared library that is not a VoxLab mapper plugin: it exports something else.
extern "C" __attribute__((visibility("default"))) int some_other_function(void) { return 42; }
