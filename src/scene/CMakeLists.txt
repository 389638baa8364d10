# Everything that makes a Scene: scene files, glTF, the built-in scenes and
# meshes, the checks, cameras and light animation, and the BVH of its
# triangles that rays traverse. No Vulkan: the fuzz targets (tests/fuzz/)
# link this layer and the ones below it only.
illum_layer(illum_scene
  SOURCES builtin_meshes.cpp builtin_scenes.cpp bvh.cpp camera.cpp environment_sources.cpp gltf_file.cpp gltf_geometry.cpp gltf_loader.cpp
          gltf_materials.cpp input_file.cpp json_depth.cpp light_animation.cpp model.cpp scene_builder.cpp
          scene_checks.cpp scene_loader.cpp
  LINKS illum_model illum::tinygltf illum::stb nlohmann_json::nlohmann_json)
