#include "input_file.h"

#include <filesystem>
#include <fstream>

#include "errors.h"

namespace illum {

std::vector<unsigned char> readInputFile(const std::string& path, uint64_t maxBytes, const std::string& tooLarge) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(path + ": no such file");
    if (!fs::is_regular_file(path, ec)) throw Error(path + ": not a regular file");
    uint64_t size = fs::file_size(path, ec);
    if (ec) throw Error(path + ": cannot be read");
    if (size > maxBytes) throw Error(path + ": " + tooLarge);
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes(size);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size))) throw Error(path + ": cannot be read");
    return bytes;
}

}  // namespace illum
