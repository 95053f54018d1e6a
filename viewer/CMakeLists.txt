# Headless renderer (VTK on OSMesa or EGL). Placeholder until the renderer lands.
add_library(mot3d_viewer INTERFACE)
