# `illum demo`: the window, the swapchain or the X11 shared-memory presenter,
# the panel (Dear ImGui), the orbit camera and the frame loop.
illum_layer(illum_demo
  SOURCES background_compiler.cpp demo.cpp demo_frame.cpp demo_input.cpp demo_ui.cpp demo_views.cpp orbit_camera.cpp swapchain.cpp window.cpp
          x11_shm_presenter.cpp
  LINKS illum_app illum::glfw illum::imgui X11::X11 X11::Xext)
