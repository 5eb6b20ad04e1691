// Catch2 owns main() in the test executables; libsystemc.so still references sc_main,
// which is never called there (the tests call sc_start themselves).
extern "C" int sc_main(int, char**) { return 0; }
