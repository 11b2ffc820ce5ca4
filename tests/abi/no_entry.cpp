// A shared library that is not a vfsim plugin: it exports a function, but no vfsim_plugin.
extern "C" __attribute__((visibility("default"))) int vfsim_abi_no_entry_answer() { return 42; }
