# The SDK: the CMake package third parties build plugins against (filled in by the plugin work).
