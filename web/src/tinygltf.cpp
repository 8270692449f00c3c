// tinygltf's implementation (Debian's libtinygltf-dev ships it as a header and a host shared
// library; the page compiles the header once, for WebAssembly). orient's glTF export writes no
// images, so the image codecs are left out.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
