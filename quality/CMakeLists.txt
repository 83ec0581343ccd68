# inertigrasp::quality (see its issue); sources are added as they land.
add_library(inertigrasp_quality INTERFACE)
add_library(inertigrasp::quality ALIAS inertigrasp_quality)
