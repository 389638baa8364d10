// tinygltf's implementation from Debian's own header (libtinygltf-dev), built
// with illum's flags when ILLUM_TINYGLTF_FROM_HEADER is on: the sanitizer and
// fuzz builds then see tinygltf's reads and branches, not only illum's.
// stb_image and stb_image_write stay in Debian's libstb.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
