# Tests of inertigrasp::planner.
