// Default sanitizer options for every executable of a KEDYN_FUZZ build (the
// fuzz target, and the kedyn CLI or tests if they are built in that tree):
// CLN keeps global caches for the whole process, so LeakSanitizer would
// report them at exit. ASAN_OPTIONS / UBSAN_OPTIONS still override these.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }
