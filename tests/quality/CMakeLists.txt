# Tests of inertigrasp::quality.
