// LD_PRELOADed by the 'sanitize' test preset only. The Vulkan loader unloads
// the driver and the validation layer at vkDestroyInstance, so what they
// leak at exit reaches LeakSanitizer as "<unknown module>" and cannot be
// told from a leak of illum's. With dlclose a no-op, every frame names its
// library, tests/lsan.supp suppresses exactly those libraries, and a leak
// of illum's own still fails the test.
extern "C" int dlclose(void*) { return 0; }
