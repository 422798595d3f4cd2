// A shared library with no swarmanoid entry points.
extern "C" int some_function() { return 42; }
