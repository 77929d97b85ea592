// Built into the DDS test programs only when OMNI_SANITIZE is on.
//
// Debian's libfastrtps 2.9 deletes its StatisticsReaderImpl through a base pointer of another
// size, so AddressSanitizer's new-delete-type-mismatch check aborts every program that deletes a
// DataReader, before any of our code could be at fault. That one check is switched off here;
// options given in ASAN_OPTIONS are applied after these defaults and still take effect.

extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
