// Compiled into the project's executables in the asan preset only: the sanitizers read these
// hooks at start-up (they must be visible: the runtime finds them in the dynamic symbol table),
// so a test binary run by hand is as clean as a ctest run.

extern "C" __attribute__((visibility("default"))) const char* __asan_default_options()
{
    return "suppressions=" SIMOX_ASAN_SUPPRESSIONS;
}

// Coin3D allocates field instances at SoDB::init that it never frees (a third-party leak).
// OMPL 1.5's LazyPRM::solve clones states it never frees (seen with fast_unwind_on_malloc=0:
// cloneState <- LazyPRM::solve; the only OMPL planner of the plugin's tests that leaks). The
// fast unwinder stops inside libompl, so the whole library is named.
extern "C" __attribute__((visibility("default"))) const char* __lsan_default_suppressions()
{
    return "leak:libCoin.so\nleak:libompl.so\n";
}
