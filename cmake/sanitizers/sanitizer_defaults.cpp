// Compiled into the project's executables in the asan preset only: the sanitizers read these
// hooks at start-up (they must be visible: the runtime finds them in the dynamic symbol table),
// so a test binary run by hand is as clean as a ctest run.

extern "C" __attribute__((visibility("default"))) const char* __asan_default_options()
{
    return "suppressions=" SIMOX_ASAN_SUPPRESSIONS;
}

// Coin3D allocates field instances at SoDB::init that it never frees (a third-party leak).
extern "C" __attribute__((visibility("default"))) const char* __lsan_default_suppressions()
{
    return "leak:libCoin.so\n";
}
