// A planted fault for check_library_flags.py: a library message naming a flag.
// "--in-a-comment" is not a fault.
const char* kMessage = "--case: no such case";
