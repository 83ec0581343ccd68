# The inertigrasp command-line tool.
