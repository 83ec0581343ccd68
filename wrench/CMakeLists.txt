# inertigrasp::wrench (see its issue); sources are added as they land.
add_library(inertigrasp_wrench INTERFACE)
add_library(inertigrasp::wrench ALIAS inertigrasp_wrench)
