# Tests of inertigrasp::closure.
