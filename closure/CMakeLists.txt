# inertigrasp::closure (see its issue); sources are added as they land.
add_library(inertigrasp_closure INTERFACE)
add_library(inertigrasp::closure ALIAS inertigrasp_closure)
