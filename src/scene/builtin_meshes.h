// Procedural meshes, named in scenes as builtin:NAME?key=value&...
//   sphere   segments (>= 3, default 32), rings (>= 2, default 16); radius 1
//   plane    subdivisions (>= 1, default 1): a 2 x 2 square in y = 0, facing +y
//   cube     edge 2, centred, one normal per face
//   torus    segments (>= 3, default 48), sides (>= 3, default 24); radii 1 and 0.35
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "model.h"

namespace illum {

// Any one built-in mesh or scene: enough for a million-triangle benchmark
// city many times over, and little enough to build in seconds.
constexpr uint64_t kMaxBuiltinTriangles = 1ull << 23;

// Throws Error naming `spec` for an unknown mesh, parameter or value.
Model builtinMesh(const std::string& spec);

// builtin:NAME?key=value&key=value, as meshes and scenes name themselves.
class BuiltinSpec {
public:
    explicit BuiltinSpec(const std::string& spec);  // throws Error for a malformed one
    // The integer parameter `key` (removed), or `fallback`; throws outside [minimum, maximum].
    int take(const char* key, int fallback, int minimum, int maximum);
    // Throws Error when the parameters would make more than kMaxBuiltinTriangles.
    void limitTriangles(uint64_t triangles) const;
    void finish() const;  // throws Error for a parameter nobody took
    std::string name;

private:
    std::string spec_;
    std::map<std::string, int> params_;
};

MeshPart makeSphere(int segments, int rings);
MeshPart makePlane(int subdivisions);
MeshPart makeCube();
MeshPart makeTorus(int segments, int sides);

}  // namespace illum
