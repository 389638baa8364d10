// The one place that knows which tinygltf a Debian release ships: 2.7 on
// Debian 12, 2.9 on Debian 13. 2.9 adds FsCallbacks::GetFileSizeInBytes, and
// its SetFsCallbacks returns false and keeps its own file access (reading
// anywhere on disk) when any member is missing, so a file-size callback is
// given where the member exists and the result is checked.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <type_traits>
#include <vector>

namespace illum {

// Plain function pointers: 2.7's callbacks are pointers, 2.9's std::function.
struct GltfFileAccess {
    bool (*exists)(const std::string& file, void* user);
    std::string (*expand)(const std::string& file, void* user);
    bool (*read)(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user);
    bool (*write)(std::string* err, const std::string& file, const std::vector<unsigned char>& bytes, void* user);
    bool (*size)(size_t* size, std::string* err, const std::string& file, void* user);  // asked by 2.9 only
    void* user;
};

// False where tinygltf refused the callbacks (then it must not load anything).
template <typename Loader = tinygltf::TinyGLTF, typename Callbacks = tinygltf::FsCallbacks>
bool setGltfFileAccess(Loader& loader, const GltfFileAccess& access) {
    Callbacks callbacks{};
    callbacks.FileExists = access.exists;
    callbacks.ExpandFilePath = access.expand;
    callbacks.ReadWholeFile = access.read;
    callbacks.WriteWholeFile = access.write;
    if constexpr (requires(Callbacks c) { c.GetFileSizeInBytes; }) callbacks.GetFileSizeInBytes = access.size;
    callbacks.user_data = access.user;
    if constexpr (std::is_same_v<decltype(loader.SetFsCallbacks(callbacks)), bool>) {
        return loader.SetFsCallbacks(callbacks);
    } else {
        loader.SetFsCallbacks(callbacks);
        return true;
    }
}

}  // namespace illum
