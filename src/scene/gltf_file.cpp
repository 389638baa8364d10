// The glTF file before tinygltf reads it, and tinygltf's reading of it
// (shared/docs/gltf-hardening.md): the checks tinygltf 2.7 does not make,
// and callbacks that keep its file access inside the model's folder.
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gltf_reading.h"
#include "json_depth.h"
#include "tinygltf_compat.h"

namespace illum::gltf {
namespace {

namespace fs = std::filesystem;

uint32_t le32(const unsigned char* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (uint32_t(p[3]) << 24); }

// The GLB container, checked before tinygltf reads it (it over-reads a BIN
// chunk that runs up to 8 bytes past the end). Returns the JSON chunk.
std::string checkGlb(const std::string& path, const std::vector<unsigned char>& bytes) {
    if (bytes.size() < 12 || std::memcmp(bytes.data(), "glTF", 4) != 0) fail(path, "not a GLB file (bad magic)");
    if (le32(&bytes[4]) != 2) fail(path, "GLB version " + std::to_string(le32(&bytes[4])) + " (only 2 is read)");
    uint64_t total = le32(&bytes[8]);
    if (total > bytes.size()) fail(path, "truncated GLB (header says " + std::to_string(total) + " bytes, file has " + std::to_string(bytes.size()) + ")");
    uint64_t offset = 12;
    std::string json;
    for (int chunk = 0; offset < total; ++chunk) {
        if (offset + 8 > total) fail(path, "truncated GLB chunk header");
        uint64_t length = le32(&bytes[offset]);
        uint32_t type = le32(&bytes[offset + 4]);
        if (offset + 8 + length > total) fail(path, "truncated GLB chunk (runs past the end of the file)");
        if (chunk == 0) {
            if (type != 0x4E4F534Au) fail(path, "GLB does not start with a JSON chunk");
            json.assign(reinterpret_cast<const char*>(&bytes[offset + 8]), length);
        }
        offset += 8 + length;
    }
    if (json.empty()) fail(path, "GLB has no JSON chunk");
    return json;
}

// A buffer of byteLength 0 makes tinygltf throw std::out_of_range.
void checkBufferLengths(const std::string& path, const nlohmann::json& doc) {
    if (!doc.contains("buffers")) return;
    const auto& buffers = doc["buffers"];
    if (!buffers.is_array()) fail(path, "'buffers' is not an array");
    for (size_t i = 0; i < buffers.size(); ++i) {
        const auto& length = buffers[i].is_object() ? buffers[i].value("byteLength", nlohmann::json()) : nlohmann::json();
        if (!length.is_number() || !(length.get<double>() >= 1.0))
            fail(path, "buffers[" + std::to_string(i) + "].byteLength must be >= 1");
    }
}

// The indices inside extensions that tinygltf reads with GetNumberAsInt,
// which converts a real as it is: undefined past int's range (the glTF
// fuzzer found "light": 1.1e40 under UBSan), and 0 from what is no number.
// Debian 13's tinygltf reads all of these while it parses; Debian 12's reads
// none, and illum reads the light itself. Each must be an index.
void checkExtensionIndices(const std::string& path, const nlohmann::json& doc) {
    auto checkIndexAt = [&](const nlohmann::json& value, const std::string& where) {
        const int largest = std::numeric_limits<int>::max();
        double index = value.is_number() ? value.get<double>() : -1.0;
        if (!(index >= 0.0 && index <= double(largest) && index == std::floor(index)))
            fail(path, where + " is not an index (a whole number from 0 to " + std::to_string(largest) + ")");
    };
    // Calls check(extension, where) for each object's extension `name`.
    auto eachExtension = [&](const char* list, const char* name, auto check) {
        const auto objects = doc.find(list);
        if (objects == doc.end() || !objects->is_array()) return;  // tinygltf refuses these itself
        for (size_t i = 0; i < objects->size(); ++i) {
            const auto& object = (*objects)[i];
            if (!object.is_object() || !object.contains("extensions") || !object["extensions"].is_object()) continue;
            const auto extension = object["extensions"].find(name);
            if (extension != object["extensions"].end())
                check(*extension, std::string(list) + "[" + std::to_string(i) + "].extensions." + name);
        }
    };
    // The index this extension must name (glTF requires it).
    auto oneIndex = [&](const char* key) {
        return [&, key](const nlohmann::json& extension, const std::string& where) {
            const nlohmann::json none;
            checkIndexAt(extension.is_object() ? extension.value(key, none) : none, where + "." + key);
        };
    };
    // A list of indices, where the extension has one.
    auto indexList = [&](const char* key) {
        return [&, key](const nlohmann::json& extension, const std::string& where) {
            if (!extension.is_object() || !extension.contains(key) || !extension[key].is_array()) return;
            for (size_t j = 0; j < extension[key].size(); ++j)
                checkIndexAt(extension[key][j], where + "." + key + "[" + std::to_string(j) + "]");
        };
    };
    eachExtension("nodes", "KHR_lights_punctual", oneIndex("light"));
    eachExtension("nodes", "KHR_audio", oneIndex("emitter"));
    eachExtension("nodes", "MSFT_lod", indexList("ids"));
    eachExtension("materials", "MSFT_lod", indexList("ids"));
    eachExtension("scenes", "KHR_audio", indexList("emitters"));
}

// What tinygltf assumes of the JSON and does not check.
void checkJsonForTinygltf(const std::string& path, const std::string& json) {
    nlohmann::json doc = nlohmann::json::parse(json, nullptr, false);
    if (doc.is_discarded()) fail(path, "malformed JSON");
    if (!doc.is_object()) fail(path, "JSON is not an object");
    checkBufferLengths(path, doc);
    checkExtensionIndices(path, doc);
}

struct FileAccess {
    fs::path root;  // canonical folder of the model
};

bool insideRoot(const FileAccess& access, const std::string& file, fs::path* resolved) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::path(file), ec);
    if (ec) return false;
    auto [rootEnd, _] = std::mismatch(access.root.begin(), access.root.end(), p.begin(), p.end());
    if (rootEnd != access.root.end()) return false;
    if (resolved) *resolved = p;
    return fs::is_regular_file(p, ec);
}

// Says whether the file is there at all: readWholeFile then refuses one
// outside the model's folder with a message that says so.
bool fileExists(const std::string& file, void*) {
    std::error_code ec;
    return fs::is_regular_file(file, ec);
}

std::string expandFilePath(const std::string& file, void*) { return file; }

// tinygltf's error text in illum's form: its lines joined by "; ", the
// ones about a file it could not read said as illum says them ("'a.bin'
// is missing beside the model", not "File not found : a.bin"), the rest as
// they are, less their trailing punctuation.
std::string inIllumsWords(const std::string& err) {
    static const std::vector<std::pair<std::string, std::string>> kFileProblems = {
        {"File not found : ", "is missing beside the model"},
        {"File open error : ", "cannot be opened"},
        {"File read error : ", "cannot be read"},
        {"Failed to read file: ", "cannot be read"},
        {"File is empty : ", "is empty"},
        {"Invalid file size : ", "has the wrong size"},
        {"File size mismatch : ", "has the wrong size"}};
    std::string out;
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);) {
        while (!line.empty() && (line.back() == ' ' || line.back() == ';' || line.back() == '.' || line.back() == '\r'))
            line.pop_back();
        if (line.empty()) continue;
        for (const auto& [prefix, problem] : kFileProblems)
            if (line.rfind(prefix, 0) == 0) {
                std::string file = line.substr(prefix.size());
                file = file.substr(0, file.find(','));  // "a.bin, requestedBytes ...": the name
                line = "'" + file + "' " + problem;
                break;
            }
        if (out.find(line) == std::string::npos) out += (out.empty() ? "" : "; ") + line;
    }
    return out.empty() ? "could not be loaded" : out;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& file, void* user) {
    const FileAccess& access = *static_cast<FileAccess*>(user);
    fs::path resolved;
    if (!insideRoot(access, file, &resolved)) {
        if (err) *err += "'" + file + "' is missing or outside the model's folder; ";
        return false;
    }
    std::error_code ec;
    if (fs::file_size(resolved, ec) > kMaxFileBytes) {
        if (err) *err += "'" + file + "' is larger than 512 MiB; ";
        return false;
    }
    std::ifstream in(resolved, std::ios::binary);
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return bool(in) || in.eof();
}

// tinygltf 2.9 asks for a file's size before it reads it; the same confinement.
bool fileSize(size_t* size, std::string* err, const std::string& file, void* user) {
    const FileAccess& access = *static_cast<FileAccess*>(user);
    fs::path resolved;
    std::error_code ec;
    if (!insideRoot(access, file, &resolved) || (*size = size_t(fs::file_size(resolved, ec)), ec)) {
        if (err) *err += "'" + file + "' is missing or outside the model's folder; ";
        return false;
    }
    return true;
}

bool refuseWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Keeps the encoded bytes for illum to decode after validation; an image in a
// buffer view is left alone here (tinygltf hands over an unchecked pointer).
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
    image->as_is = true;
    if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

}  // namespace

tinygltf::Model parseFile(const std::vector<unsigned char>& bytes, const std::string& path) {
    if (bytes.size() > kMaxFileBytes) fail(path, "larger than 512 MiB");
    bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    std::string lower = path;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (!binary && lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".glb") == 0)
        fail(path, "not a GLB file (bad magic)");
    std::string json = binary ? checkGlb(path, bytes) : std::string(bytes.begin(), bytes.end());
    checkJsonDepth(path, json.data(), json.size());
    checkJsonForTinygltf(path, json);

    std::error_code ec;
    FileAccess access{fs::weakly_canonical(fs::absolute(path), ec).parent_path()};
    tinygltf::TinyGLTF loader;
    if (!setGltfFileAccess(loader, {fileExists, expandFilePath, readWholeFile, refuseWrite, fileSize, &access}))
        fail(path, "tinygltf refused illum's file access callbacks");
    loader.SetImageLoader(keepImageBytes, nullptr);
    tinygltf::Model gltf;
    std::string err, warn;
    std::string baseDir = fs::path(path).parent_path().string();
    bool ok = false;
    try {
        if (binary)
            ok = loader.LoadBinaryFromMemory(&gltf, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir);
        else
            ok = loader.LoadASCIIFromString(&gltf, &err, &warn, json.data(), unsigned(json.size()), baseDir);
    } catch (const std::exception& e) {
        fail(path, std::string("tinygltf failed: ") + e.what());
    }
    if (!ok) fail(path, inIllumsWords(err));
    return gltf;
}

}  // namespace illum::gltf
