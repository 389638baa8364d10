# The illumination model in plain C++: lights, materials, the double-precision
# reference of the model, PBR to Phong, mip chains and colour encoding. No
# Vulkan and no I/O. shaders/shared_types.h is the contract with the GLSL.
illum_layer(illum_model
  SOURCES colour_encoding.cpp environment.cpp material_mapping.cpp mipmaps.cpp reference_model.cpp
  LINKS illum_base illum::glm)
target_include_directories(illum_model PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
