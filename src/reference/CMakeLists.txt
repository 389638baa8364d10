# The CPU reference renderer: a pixel as the model gives it, in double
# precision, with the textures and shadows it reads. The tests and
# `illum explain` hold the GPU's pixels against it.
illum_layer(illum_reference
  SOURCES reference_evaluation.cpp reference_pixel.cpp reference_rays.cpp reference_textures.cpp shadow_tracer.cpp
  LINKS illum_scene)
