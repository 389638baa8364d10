#include "json_depth.h"

#include "errors.h"

namespace illum {

void checkJsonDepth(const std::string& path, const char* text, size_t size) {
    size_t depth = 0;
    bool inString = false;
    for (size_t i = 0; i < size; ++i) {
        char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '{' || c == '[') {
            if (++depth > kMaxJsonDepth)
                throw Error(path + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        } else if ((c == '}' || c == ']') && depth > 0) {
            --depth;
        }
    }
}

}  // namespace illum
