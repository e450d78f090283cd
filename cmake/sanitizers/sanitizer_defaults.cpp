// Compiled into the project's executables in the asan preset only: the sanitizers read these
// hooks at start-up (they must be visible: the runtime finds them in the dynamic symbol table),
// so a test binary run by hand is as clean as a ctest run.

extern "C" __attribute__((visibility("default"))) const char* __asan_default_options()
{
    return "suppressions=" SIMOX_ASAN_SUPPRESSIONS;
}

// LeakSanitizer's suppressions: cmake/sanitizers/lsan.supp (each entry with its reason), beside
// asan.supp. The hook runs while the sanitizer starts, before shadow memory exists: it allocates
// nothing and is not instrumented.
extern "C" __attribute__((visibility("default"), no_sanitize_address, no_sanitize("undefined"))) const char*
__lsan_default_options()
{
    static char options[4096] = "";
    if (options[0] == '\0')
    {
        const char prefix[] = "suppressions=";
        const char* asan = SIMOX_ASAN_SUPPRESSIONS; // ".../cmake/sanitizers/asan.supp"
        unsigned n = 0;
        for (const char* c = prefix; *c != '\0' && n + 1 < sizeof options; ++c)
            options[n++] = *c;
        const unsigned start = n;
        for (const char* c = asan; *c != '\0' && n + 1 < sizeof options; ++c)
            options[n++] = *c;
        options[n] = '\0';
        // ".../asan.supp" -> ".../lsan.supp"
        for (unsigned i = n; i > start; --i)
            if (options[i - 1] == '/')
            {
                options[i] = 'l';
                break;
            }
    }
    return options;
}
