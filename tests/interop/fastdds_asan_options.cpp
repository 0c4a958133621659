// AddressSanitizer defaults for the Fast DDS interop test binary only. Fast DDS 2.9 (Debian
// libfastrtps 2.9.1) deletes its StatisticsReaderImpl (64 bytes) through a base RTPSReader
// pointer of another size when a DataReader is destroyed: a new-delete-type-mismatch inside
// libfastrtps, not in this project's code. That one check is turned off here; every other check
// stays on, and the ASAN_OPTIONS environment still overrides these defaults.

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GYROCOMPASS_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define GYROCOMPASS_ASAN 1
#endif

#ifdef GYROCOMPASS_ASAN
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
#endif
