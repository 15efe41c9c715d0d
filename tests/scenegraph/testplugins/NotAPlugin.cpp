// A shared library with the plugin prefix but no entry point.
extern "C" int hes_something_else() {
  return 42;
}
