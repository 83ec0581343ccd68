# Tests of inertigrasp::wrench.
